num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.6010918206959133
        joint_name: shoulder_pan_joint
      - position: -1.668006397929897
        joint_name: shoulder_lift_joint
      - position: 1.822866989258334
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -0.1406732282102361
      - joint_name: wrist_2_joint
        position: 0.7409174506012327
      - joint_name: wrist_3_joint
        position: 3.122072755104619
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
group_name: manipulator
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]