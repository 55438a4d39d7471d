workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.41338243254827
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.530466364773757
      - joint_name: elbow_joint
        position: 1.269374521538397
      - position: 0.2620594953508892
        joint_name: wrist_1_joint
      - position: 2.139534054992309
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.132203528660674
group_name: manipulator
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood