start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.274706618460749
        joint_name: shoulder_pan_joint
      - position: -0.06892986926253181
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.2997323636701811
      - joint_name: wrist_1_joint
        position: -1.79664851410391
      - position: -1.579066653750574
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.2247561311312
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: manipulator
max_velocity_scaling_factor: 0