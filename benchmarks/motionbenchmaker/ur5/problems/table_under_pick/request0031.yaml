goal_constraints:
  - joint_constraints:
      - position: 0.02669978908633463
        joint_name: shoulder_pan_joint
      - position: -0.9745609367878444
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.7059578555884607
      - joint_name: wrist_1_joint
        position: 0.2685215122583752
      - joint_name: wrist_2_joint
        position: 1.507156746665029
      - position: 3.139553975756274
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    position: [-0.0160010569037762, -0.9053853853088174, 1.790055355500897, -0.8836972551117201, 1.466914147533259, -3.139126145380304, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator