group_name: manipulator
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.71061053177216
      - joint_name: shoulder_lift_joint
        position: -2.445352464016054
      - position: -1.368252039951061
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -0.8978102398160497
      - position: 1.562073324619412
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.2914634738982984
max_velocity_scaling_factor: 0