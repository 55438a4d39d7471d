goal_constraints:
  - joint_constraints:
      - position: 2.814913834895958
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.045558850138838
      - position: -1.277272742906329
        joint_name: elbow_joint
      - position: -2.962996924691283
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.215614303298367
      - position: -3.139293805379381
        joint_name: wrist_3_joint
group_name: manipulator
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [2.921911475839703, -2.47963352447736, -1.975010606441617, -1.827386494258716, -1.104106266452823, 3.140058658202756, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2