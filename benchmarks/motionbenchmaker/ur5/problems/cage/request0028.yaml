planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: manipulator
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -0.4182350402449935
        joint_name: shoulder_pan_joint
      - position: -0.3534436769846413
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.9718897894629657
      - position: -2.194647568875549
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.559971361005429
      - position: -0.1550411209658081
        joint_name: wrist_3_joint