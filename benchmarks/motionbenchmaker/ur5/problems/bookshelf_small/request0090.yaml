max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.717788769122818
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.061947686931669
      - joint_name: elbow_joint
        position: 2.510817449568095
      - position: 2.702062199041831
        joint_name: wrist_1_joint
      - position: -1.778382450558371
        joint_name: wrist_2_joint
      - position: 0.001688446303373926
        joint_name: wrist_3_joint
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""