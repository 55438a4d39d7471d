max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -2.832473119840576
        joint_name: shoulder_pan_joint
      - position: -1.921063562409279
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -2.177920679928838
      - position: -2.196405032933384
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -2.344386659512685
      - position: 3.130523643986287
        joint_name: wrist_3_joint
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2