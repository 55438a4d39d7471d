max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: -2.394357607126985
        joint_name: shoulder_pan_joint
      - position: -1.460206405115606
        joint_name: shoulder_lift_joint
      - position: -2.047384868033896
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.3519498943126322
      - joint_name: wrist_2_joint
        position: 0.7522299357406927
      - position: 0.01205356551432658
        joint_name: wrist_3_joint
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood