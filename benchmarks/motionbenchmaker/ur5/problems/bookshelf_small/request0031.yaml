max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.525866275471216
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -3.024962250769217
      - joint_name: elbow_joint
        position: 2.519618156841605
      - joint_name: wrist_1_joint
        position: -2.628892748147519
      - joint_name: wrist_2_joint
        position: 0.6027882911487235
      - joint_name: wrist_3_joint
        position: -0.01463099552838359