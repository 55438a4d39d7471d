group_name: manipulator
allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -0.7081799392218423
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.344525338184865
      - position: 0.9169560341981219
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.702752755673379
      - joint_name: wrist_2_joint
        position: -2.259641586815896
      - joint_name: wrist_3_joint
        position: 0.01296958359883101
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0