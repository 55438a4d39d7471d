num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.197777128680342
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.213602764406455
      - joint_name: elbow_joint
        position: -1.468455140176448
      - position: 0.5463595650698218
        joint_name: wrist_1_joint
      - position: 2.005383517302532
        joint_name: wrist_2_joint
      - position: -0.001260312302294274
        joint_name: wrist_3_joint
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: manipulator
allowed_planning_time: 60
planner_id: BKPIECEGood