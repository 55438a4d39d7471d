allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.54450093617725
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.307569238320956
      - joint_name: elbow_joint
        position: -1.886644681974895
      - joint_name: wrist_1_joint
        position: 0.04958560393487313
      - position: 1.377152039303854
        joint_name: wrist_2_joint
      - position: 0.000931898572056966
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]