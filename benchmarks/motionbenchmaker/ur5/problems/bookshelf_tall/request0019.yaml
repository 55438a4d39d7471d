workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.3460636599840653
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.578949848974117
      - joint_name: elbow_joint
        position: 2.125228892502569
      - joint_name: wrist_1_joint
        position: -0.5466769334863987
      - joint_name: wrist_2_joint
        position: 0.6958392169752345
      - position: 3.135764023906301
        joint_name: wrist_3_joint
group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60