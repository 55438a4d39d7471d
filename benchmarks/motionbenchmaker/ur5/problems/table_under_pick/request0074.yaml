goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.615061069558435
      - position: -2.089862082418823
        joint_name: shoulder_lift_joint
      - position: -0.896063360616935
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 2.986237341363859
      - position: -1.46195052745223
        joint_name: wrist_2_joint
      - position: 3.138970903741586
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: manipulator
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [-2.575562003436842, -2.688445900735625, -1.688201563146355, 1.232288485247382, 1.42536442746134, 0.001390473039153251, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]