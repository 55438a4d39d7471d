group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: 0.06353146690696126
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.5553341551261184
      - joint_name: elbow_joint
        position: 1.103106191109477
      - position: -2.110286181977282
        joint_name: wrist_1_joint
      - position: -1.567957841814621
        joint_name: wrist_2_joint
      - position: -0.1767149625016041
        joint_name: wrist_3_joint
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0