planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.204006185216997
      - position: -0.4696920462102259
        joint_name: shoulder_lift_joint
      - position: 1.637867926735371
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.171490633721808
      - joint_name: wrist_2_joint
        position: 0.7945690759839465
      - joint_name: wrist_3_joint
        position: -3.139830325793031
max_velocity_scaling_factor: 0