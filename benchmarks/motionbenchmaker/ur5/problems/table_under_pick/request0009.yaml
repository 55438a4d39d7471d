group_name: manipulator
max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.911937519806332
      - joint_name: shoulder_lift_joint
        position: -2.280881172879676
      - joint_name: elbow_joint
        position: -0.6647262980081479
      - joint_name: wrist_1_joint
        position: 2.946335658528221
      - joint_name: wrist_2_joint
        position: -1.374682979643468
      - position: -3.139319757038528
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [-0.1862479317103309, -0.3786995310773014, 1.631696330051233, 1.890231218375707, -1.348306041907909, -0.0016667900838655, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]