start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: -0.07613837290426598
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.01459909860614626
      - joint_name: elbow_joint
        position: -2.39670617744053
      - joint_name: wrist_1_joint
        position: -0.737204121924849
      - joint_name: wrist_2_joint
        position: -1.562414291805308
      - joint_name: wrist_3_joint
        position: -0.003975904665729367
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood