group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: -2.488510624937454
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.181704526176085
      - position: -1.61635224597557
        joint_name: elbow_joint
      - position: 2.788511813549563
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -0.9267512611168506
      - position: 3.141546060036378
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0