goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2101993667486614
      - position: -1.397095012707958
        joint_name: shoulder_lift_joint
      - position: 1.596131605262239
        joint_name: elbow_joint
      - position: -0.1978903186313414
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.44054000829225
      - joint_name: wrist_3_joint
        position: 3.140129932037612
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-2.809811809572044, -2.348210105685159, -2.201564381898917, -1.731257156450041, -1.159793949599004, -3.140039125220532, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0