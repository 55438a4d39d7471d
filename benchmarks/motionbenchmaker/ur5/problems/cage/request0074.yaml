allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: -2.546918003648877
        joint_name: shoulder_pan_joint
      - position: -2.698521143559493
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.134604628826181
      - position: -0.8721505349213442
        joint_name: wrist_1_joint
      - position: 1.570699856426204
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.2084967235847436
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
max_velocity_scaling_factor: 0