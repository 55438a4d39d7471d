start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: -2.411339899791002
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.296420554314392
      - joint_name: elbow_joint
        position: 1.49435056400935
      - position: 2.944459026622645
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -0.5371584177633412
      - joint_name: wrist_3_joint
        position: 0.001485666849609688
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood