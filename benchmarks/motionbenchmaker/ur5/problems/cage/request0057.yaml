workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: manipulator
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.602512526087802
      - joint_name: shoulder_lift_joint
        position: -2.6333332993282
      - joint_name: elbow_joint
        position: -1.132817498691392
      - position: -0.9394396960854058
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.56757440978017
      - position: 0.2776122671675818
        joint_name: wrist_3_joint
allowed_planning_time: 60