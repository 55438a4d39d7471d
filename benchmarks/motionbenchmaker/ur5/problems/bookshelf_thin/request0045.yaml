max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 0.3313937911128478
        joint_name: shoulder_pan_joint
      - position: -1.292004892589473
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.326800022513986
      - joint_name: wrist_1_joint
        position: 3.102605767020785
      - position: -1.989120208836804
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.01055729178294134
max_velocity_scaling_factor: 0