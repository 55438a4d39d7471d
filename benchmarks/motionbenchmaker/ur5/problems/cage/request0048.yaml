workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: manipulator
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -3.007705258554761
      - joint_name: shoulder_lift_joint
        position: -2.511185026654582
      - position: -1.227788713745924
        joint_name: elbow_joint
      - position: -0.9806338577780757
        joint_name: wrist_1_joint
      - position: 1.568731903261561
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.1299986655334154
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]