goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2741548703330232
      - position: -0.3719135392139603
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.8158166852757582
      - position: -2.019440617165628
        joint_name: wrist_1_joint
      - position: -1.566926642616348
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.3259637084975103
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
group_name: manipulator