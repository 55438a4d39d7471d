max_acceleration_scaling_factor: 0
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: -0.4842299181549095
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.1650218769312503
      - joint_name: elbow_joint
        position: 0.9290865337348464
      - joint_name: wrist_1_joint
        position: -1.099193441368455
      - position: 1.9619147275452
        joint_name: wrist_2_joint
      - position: -3.137178902411892
        joint_name: wrist_3_joint
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
allowed_planning_time: 60