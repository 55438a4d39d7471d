planner_id: BKPIECEGood
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: 1.042706166535587
        joint_name: shoulder_pan_joint
      - position: -1.185167731613101
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.400689028117319
      - joint_name: wrist_1_joint
        position: -0.2147135192119641
      - joint_name: wrist_2_joint
        position: 1.244073735890098
      - joint_name: wrist_3_joint
        position: -3.14159265
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.001657263350529, -0.6447251953468974, 1.88187376884999, -1.238383543693262, 1.201590357484669, -3.140841360761412, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
num_planning_attempts: 2