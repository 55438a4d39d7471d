group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0.3648524730645967, -0.8270801322937568, 1.963659963787516, -1.136930148543372, 1.441794550532183, -3.141344950876392, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.3138293825207156
      - joint_name: shoulder_lift_joint
        position: -1.225664955972091
      - joint_name: elbow_joint
        position: 1.271989369191608
      - position: -0.04872142033453468
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.391513094899407
      - joint_name: wrist_3_joint
        position: -3.138327340249002
allowed_planning_time: 60
max_velocity_scaling_factor: 0