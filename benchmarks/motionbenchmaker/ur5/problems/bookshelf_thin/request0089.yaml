group_name: manipulator
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.8261472555011586
        joint_name: shoulder_pan_joint
      - position: 0.1141547720192672
        joint_name: shoulder_lift_joint
      - position: 1.151994542488004
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.270624915426504
      - joint_name: wrist_2_joint
        position: 1.726919672798691
      - joint_name: wrist_3_joint
        position: 3.137726115460414
num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0