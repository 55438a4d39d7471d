num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2133891604174809
      - joint_name: shoulder_lift_joint
        position: -0.4611259511433831
      - joint_name: elbow_joint
        position: 1.258757353770622
      - joint_name: wrist_1_joint
        position: -2.35845280893222
      - joint_name: wrist_2_joint
        position: -1.566211583952325
      - position: -0.08703382628816438
        joint_name: wrist_3_joint
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
allowed_planning_time: 60