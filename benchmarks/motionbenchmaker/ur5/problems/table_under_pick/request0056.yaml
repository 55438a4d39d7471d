max_velocity_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [-0.2406812594809134, -0.9717327822397837, 2.167323651962843, -1.193832974789059, 1.132609528351497, 3.141108086752592, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.1828118675599746
      - joint_name: shoulder_lift_joint
        position: -1.279125062381428
      - joint_name: elbow_joint
        position: 1.269243215987605
      - position: 0.01060503323189999
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.191841888868991
      - joint_name: wrist_3_joint
        position: 3.14143012059749