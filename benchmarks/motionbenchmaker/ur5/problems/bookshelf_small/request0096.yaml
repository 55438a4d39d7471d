max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 2.172564280660181
      - joint_name: shoulder_lift_joint
        position: -1.254434328378232
      - position: -1.122289976481888
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 2.367707108345499
      - joint_name: wrist_2_joint
        position: -1.06852478013181
      - position: -3.137352713563087
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
group_name: manipulator
planner_id: BKPIECEGood