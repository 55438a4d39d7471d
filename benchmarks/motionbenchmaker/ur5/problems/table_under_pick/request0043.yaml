num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-2.505158765224037, -2.92132680841523, -1.418598593278449, 1.196210759194367, 1.353106125527531, 4.86218642327827e-06, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: 0.2119140947077582
        joint_name: shoulder_pan_joint
      - position: -0.979525264824719
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.008223970896722
      - joint_name: wrist_1_joint
        position: -0.02797671583008193
      - joint_name: wrist_2_joint
        position: 1.367143261065206
      - joint_name: wrist_3_joint
        position: 3.141134633936824
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: manipulator
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
allowed_planning_time: 60