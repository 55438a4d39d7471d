start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0.5603915794086285, -0.2434966118667731, 1.438883503409928, 1.945309093623158, -1.45193024280185, -0.002563467289683306, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
group_name: manipulator
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.6468177390904729
      - position: -0.9051114577620177
        joint_name: shoulder_lift_joint
      - position: 0.8606156926454209
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.04233135668501913
      - position: 1.536671027421166
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.139034732405093
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood