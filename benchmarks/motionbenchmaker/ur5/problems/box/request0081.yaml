max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.3366033045585801
        joint_name: shoulder_pan_joint
      - position: -0.5809835486430337
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.325253832862407
      - position: -2.321037498183391
        joint_name: wrist_1_joint
      - position: -1.562151898121156
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.1090022852394575
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
group_name: manipulator