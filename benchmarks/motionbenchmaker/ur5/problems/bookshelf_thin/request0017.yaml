start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: manipulator
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.7834145961933452
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.231056717968376
      - joint_name: elbow_joint
        position: 1.411541059860969
      - position: -0.1769231800920998
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.313049137725987
      - joint_name: wrist_3_joint
        position: 3.134156598881173