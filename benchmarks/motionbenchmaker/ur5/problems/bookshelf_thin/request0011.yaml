max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.007288536095614404
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.9184389468235029
      - joint_name: elbow_joint
        position: 1.438421713952829
      - position: 2.609933989686811
        joint_name: wrist_1_joint
      - position: -0.8663943594658917
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.01735042794337696
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]