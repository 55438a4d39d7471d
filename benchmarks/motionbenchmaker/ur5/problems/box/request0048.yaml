planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 1.415434960487443
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.3409689289450594
      - position: 0.8528419044797383
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.091320068494784
      - position: -1.566989565220803
        joint_name: wrist_2_joint
      - position: 0.07017216413544602
        joint_name: wrist_3_joint
group_name: manipulator
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
max_velocity_scaling_factor: 0