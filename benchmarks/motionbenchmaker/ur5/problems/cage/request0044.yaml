num_planning_attempts: 2
group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: 0.317672434391382
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.5195205342989984
      - joint_name: elbow_joint
        position: 1.379782905758641
      - joint_name: wrist_1_joint
        position: -2.431948596186363
      - position: -1.572876390601326
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.09785849101584337
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""