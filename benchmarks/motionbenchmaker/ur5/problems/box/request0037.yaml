start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.9668701939110146
      - position: -0.411284253143576
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.229839451839136
      - joint_name: wrist_1_joint
        position: -2.381922422119005
      - position: -1.569705718737966
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.06042015537163545
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
group_name: manipulator