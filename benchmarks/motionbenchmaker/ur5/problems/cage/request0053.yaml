max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.2135524436892079
      - position: -0.2973500702945276
        joint_name: shoulder_lift_joint
      - position: 0.8417586472974081
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.108903948198113
      - joint_name: wrist_2_joint
        position: -1.564269363344299
      - position: -0.08057746071223718
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0