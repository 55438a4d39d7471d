num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.610502998898272
      - position: -2.037772920637968
        joint_name: shoulder_lift_joint
      - position: -0.9605234170926215
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 3.000350955661096
      - position: -1.300351543843023
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.139122067298546
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-2.46691205755647, -2.177228896637945, -2.004906819021064, -2.103036972801322, -1.154520485505501, -3.138221081799272, 0, 0, 0, 0, 0, 0]
group_name: manipulator
planner_id: BKPIECEGood