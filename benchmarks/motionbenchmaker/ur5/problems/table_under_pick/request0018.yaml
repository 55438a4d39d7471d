num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
group_name: manipulator
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 1.124716226426783
      - joint_name: shoulder_lift_joint
        position: -1.279631561644629
      - joint_name: elbow_joint
        position: 1.299003927790503
      - position: -0.01832236875310394
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.546192214484458
      - position: -3.139989084112332
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [-1.592630632567864, -2.254270022497177, -2.020688617568752, -2.005964508651038, -1.174255717798605, 3.141047314736111, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]