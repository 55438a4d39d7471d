num_planning_attempts: 2
group_name: manipulator
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.16089941190363
        joint_name: shoulder_pan_joint
      - position: 0.06868658620270744
        joint_name: shoulder_lift_joint
      - position: -1.229145251784134
        joint_name: elbow_joint
      - position: -1.997285175549313
        joint_name: wrist_1_joint
      - position: -0.5824716444745687
        joint_name: wrist_2_joint
      - position: 0.006498870899866482
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]