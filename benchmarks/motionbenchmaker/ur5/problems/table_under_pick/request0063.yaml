num_planning_attempts: 2
group_name: manipulator
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: 0.9182375664257466
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.164307746341393
      - position: 1.243127190492473
        joint_name: elbow_joint
      - position: -0.07930323652247527
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.296147038429472
      - position: -3.141012119758981
        joint_name: wrist_3_joint
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0.7612459979496222, -0.7985076198536125, 2.03196444462024, -1.236498651260436, 1.141658852957045, -3.140210329967167, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0