group_name: manipulator
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.550027246013364
      - joint_name: shoulder_lift_joint
        position: -0.4601898941375553
      - position: -1.105656166307619
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.556308035187959
      - position: -0.4130242568617408
        joint_name: wrist_2_joint
      - position: -0.0110835191603562
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2