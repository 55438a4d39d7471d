goal_constraints:
  - joint_constraints:
      - position: -0.006034511839419702
        joint_name: shoulder_pan_joint
      - position: -1.494247934052059
        joint_name: shoulder_lift_joint
      - position: 1.238247495393013
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.2593017601078582
      - position: 1.765033964793476
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.135953100639503
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""