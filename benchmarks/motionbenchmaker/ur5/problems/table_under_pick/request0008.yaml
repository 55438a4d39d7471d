goal_constraints:
  - joint_constraints:
      - position: -0.6344220383401371
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.306691476243814
      - joint_name: elbow_joint
        position: 1.24057315940406
      - joint_name: wrist_1_joint
        position: 0.06573202082739885
      - position: 1.39469909189649
        joint_name: wrist_2_joint
      - position: -3.138677342698784
        joint_name: wrist_3_joint
group_name: manipulator
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-0.6787295412352021, -0.9940269434177234, 2.070454059589666, -1.07854468524504, 1.349863874508863, 3.139159344878356, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0