workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 2.62479093407149
      - joint_name: shoulder_lift_joint
        position: -2.113445283704142
      - position: -1.108051986682989
        joint_name: elbow_joint
      - position: -3.062451768457438
        joint_name: wrist_1_joint
      - position: -1.370445108409137
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.140100054503038
start_state:
  joint_state:
    position: [-0.9349211484679902, -0.2011598357712248, 1.407681869729073, 1.936946198597287, -1.348532876886303, -0.001755614717081097, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood