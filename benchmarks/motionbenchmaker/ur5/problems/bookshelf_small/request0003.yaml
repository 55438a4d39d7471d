goal_constraints:
  - joint_constraints:
      - position: -2.784908719643827
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.745832912668917
      - position: -1.578080921268115
        joint_name: elbow_joint
      - position: -2.96603893719594
        joint_name: wrist_1_joint
      - position: -2.28117317582818
        joint_name: wrist_2_joint
      - position: -3.140981820987664
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: manipulator