start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-0.08697665135589147, -0.6982427867202085, 2.032450334627701, -1.332452977343359, 1.211321622931316, -3.141258827453948, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.02134142164654055
      - position: -1.171016173245234
        joint_name: shoulder_lift_joint
      - position: 1.363462766428656
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -0.1955375566705893
      - joint_name: wrist_2_joint
        position: 1.280019302621213
      - position: -3.14119995876322
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood