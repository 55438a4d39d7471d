max_acceleration_scaling_factor: 0
group_name: manipulator
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.108649185198111
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.903541697814496
      - joint_name: elbow_joint
        position: 0.6370404108926506
      - joint_name: wrist_1_joint
        position: 0.2656409579948202
      - joint_name: wrist_2_joint
        position: 1.344884337731391
      - joint_name: wrist_3_joint
        position: -3.140257958561974
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [-1.178747684117655, -0.8273405510984051, 1.70053085268428, -0.8726356442808592, 1.276396495679268, -3.140115240963154, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2