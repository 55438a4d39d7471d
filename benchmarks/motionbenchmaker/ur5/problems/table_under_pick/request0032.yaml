start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0.05903665226858384, -0.8396229731632421, 2.073711848172775, -1.235452674745027, 1.308887328043035, 3.141464784865227, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
planner_id: BKPIECEGood
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.06656012352622474
      - joint_name: shoulder_lift_joint
        position: -1.363011787620016
      - joint_name: elbow_joint
        position: 1.476482780813915
      - position: -0.1105877560826842
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.318862078439227
      - joint_name: wrist_3_joint
        position: 3.138944536005115
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0