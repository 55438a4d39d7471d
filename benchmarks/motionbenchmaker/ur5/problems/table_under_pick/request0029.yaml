group_name: manipulator
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [2.505072461276336, -2.703521738852996, -1.717259121117654, 1.278084738209516, 1.415527450545451, -0.002733933319379521, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.060346526542628
      - joint_name: shoulder_lift_joint
        position: -0.9541820744794176
      - position: 0.7699485799879878
        joint_name: elbow_joint
      - position: 0.1814839201561367
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.304928886807952
      - joint_name: wrist_3_joint
        position: -3.141102789018441
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""