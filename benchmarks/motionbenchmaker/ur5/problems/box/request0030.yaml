goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.3951313954159398
      - position: -0.4921911432554205
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.8816632082379146
      - joint_name: wrist_1_joint
        position: -1.958388879333475
      - position: -1.57470535113374
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.06353072191857675
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
num_planning_attempts: 2
group_name: manipulator