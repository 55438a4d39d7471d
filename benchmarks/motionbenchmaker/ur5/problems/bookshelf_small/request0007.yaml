group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.147798546997257
      - position: -1.604535554109177
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.588130263234889
      - position: -0.004257767663303601
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 0.2199014049057598
      - joint_name: wrist_3_joint
        position: -3.112967769539464
allowed_planning_time: 60
num_planning_attempts: 2