group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.406617158609186
      - position: -0.4490394553505049
        joint_name: shoulder_lift_joint
      - position: 1.200635373853362
        joint_name: elbow_joint
      - position: -2.321133032704284
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.564168806304967
      - position: 0.06125930033987542
        joint_name: wrist_3_joint
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]