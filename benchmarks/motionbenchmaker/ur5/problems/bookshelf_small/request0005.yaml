allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: manipulator
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -3.120843128968088
        joint_name: shoulder_pan_joint
      - position: -1.81433893886145
        joint_name: shoulder_lift_joint
      - position: -1.223206319968046
        joint_name: elbow_joint
      - position: -0.109271554537436
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 2.567224933193379
      - position: -0.002933201719665334
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0