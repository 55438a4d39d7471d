max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: manipulator
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.4822437395062367
        joint_name: shoulder_pan_joint
      - position: -1.701882827665148
        joint_name: shoulder_lift_joint
      - position: 1.551001769192337
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.1501226762832044
      - position: 2.151404027440623
        joint_name: wrist_2_joint
      - position: -3.139900737424071
        joint_name: wrist_3_joint