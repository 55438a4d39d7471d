num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
group_name: manipulator
start_state:
  joint_state:
    position: [0.6085533566222212, -0.9916558724155949, 2.044664017646212, -1.053831147023665, 1.106496544816636, 3.140109094144253, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.7462692730594408
      - position: -1.197378092737097
        joint_name: shoulder_lift_joint
      - position: 1.084165851790234
        joint_name: elbow_joint
      - position: 0.1137354251935098
        joint_name: wrist_1_joint
      - position: 1.243167932151349
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.14111569145195