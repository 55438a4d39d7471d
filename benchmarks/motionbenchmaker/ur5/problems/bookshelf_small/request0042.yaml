group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: 2.709593661411977
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.181777844481476
      - position: -2.265763383943374
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 1.306066940904746
      - position: 2.402766589887503
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.007228701198977601
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0