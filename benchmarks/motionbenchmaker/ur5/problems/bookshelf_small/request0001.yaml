workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.405413448661832
      - joint_name: shoulder_lift_joint
        position: -1.37022321621894
      - joint_name: elbow_joint
        position: -1.370292445880067
      - joint_name: wrist_1_joint
        position: -0.406861795890969
      - joint_name: wrist_2_joint
        position: 0.9823829420404433
      - joint_name: wrist_3_joint
        position: 0.001183175553942223
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0