start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.1550681196759199
      - position: -1.10338859893888
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.978731468840705
      - position: -0.8721908320978742
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.679647467777144
      - joint_name: wrist_3_joint
        position: -3.135441218752636
planner_id: BKPIECEGood
group_name: manipulator
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60