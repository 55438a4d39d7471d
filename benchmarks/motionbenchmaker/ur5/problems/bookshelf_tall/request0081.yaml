goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.055886040546632
      - position: -0.2746967020994564
        joint_name: shoulder_lift_joint
      - position: 2.100037247326578
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 1.324099982525946
      - joint_name: wrist_2_joint
        position: -1.084390030926848
      - joint_name: wrist_3_joint
        position: -0.01336410217908062
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: manipulator