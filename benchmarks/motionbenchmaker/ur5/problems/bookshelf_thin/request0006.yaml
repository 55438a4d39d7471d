start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: -1.301067163947672
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.674136405817352
      - position: -1.33725880218324
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.8643977268501304
      - joint_name: wrist_2_joint
        position: 0.9855202049275236
      - joint_name: wrist_3_joint
        position: -0.002740080202896497
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
group_name: manipulator
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0