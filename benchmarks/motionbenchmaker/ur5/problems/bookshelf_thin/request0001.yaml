start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: manipulator
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 1.594218440740571
      - joint_name: shoulder_lift_joint
        position: -0.5563611167019092
      - position: 1.572711994520144
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 2.130858727782242
      - position: -1.751883538282564
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.002663486127780454
num_planning_attempts: 2
max_velocity_scaling_factor: 0