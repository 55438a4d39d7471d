planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.058556370552582, -0.9393335298127452, 1.992042067106725, -1.055202909204666, 1.42138152358706, 3.139931465152547, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: 1.024739107884976
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.127753994786142
      - joint_name: elbow_joint
        position: 1.016914302153914
      - position: 0.1094579337081678
        joint_name: wrist_1_joint
      - position: 1.388315566960535
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.1385385178206
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: manipulator
max_acceleration_scaling_factor: 0