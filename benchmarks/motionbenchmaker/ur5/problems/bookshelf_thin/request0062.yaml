group_name: manipulator
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.3463841946407356
      - position: -1.169719082804048
        joint_name: shoulder_lift_joint
      - position: 1.84387544631134
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 2.461764614265152
      - position: -0.8663168800525642
        joint_name: wrist_2_joint
      - position: -0.004241598766854832
        joint_name: wrist_3_joint