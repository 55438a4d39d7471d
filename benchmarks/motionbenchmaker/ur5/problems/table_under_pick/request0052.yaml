planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.460652319559812
        joint_name: shoulder_pan_joint
      - position: -2.040227022976598
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -0.8836420941694051
      - joint_name: wrist_1_joint
        position: 2.925940276955154
      - joint_name: wrist_2_joint
        position: -1.401038083719711
      - position: 3.138776699865848
        joint_name: wrist_3_joint
num_planning_attempts: 2
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.360454671063028, -0.5644799188858635, 1.862648099333778, 1.84241234296779, -1.421136144160186, -0.001141635714967898, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0