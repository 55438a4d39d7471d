max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.5615425481895685
      - joint_name: shoulder_lift_joint
        position: -0.6526410814685278
      - position: 1.229220894383475
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.153980070380562
      - position: -1.564443527658504
        joint_name: wrist_2_joint
      - position: -0.05425834549908807
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: manipulator