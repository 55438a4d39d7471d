allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
group_name: manipulator
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.458122539886349
      - position: -0.4259092397505341
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.037107211506943
      - joint_name: wrist_1_joint
        position: -2.18265751944304
      - joint_name: wrist_2_joint
        position: -1.564208346344152
      - position: 0.06140862362690109
        joint_name: wrist_3_joint
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0