goal_constraints:
  - joint_constraints:
      - position: -0.4177279600941348
        joint_name: shoulder_pan_joint
      - position: -0.3727182633822275
        joint_name: shoulder_lift_joint
      - position: 0.6415558977538312
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.848516260891189
      - position: -1.571190668157655
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.1701004082244622
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
group_name: manipulator