group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.7573926579848702
      - position: -0.6613161854882817
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.392018645896367
      - position: -2.309912596837743
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.577699163198191
      - position: -0.1209967007421488
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60