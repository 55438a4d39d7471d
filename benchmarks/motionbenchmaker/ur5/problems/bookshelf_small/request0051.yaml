workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.3706906468447128
      - joint_name: shoulder_lift_joint
        position: -1.748005400664499
      - joint_name: elbow_joint
        position: 1.735151920987579
      - position: -3.122037416780904
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -2.108096613736168
      - position: 0.01021512579567027
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2