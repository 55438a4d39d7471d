workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.4146047439241827
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.466714481930631
      - joint_name: elbow_joint
        position: 0.9044313486981052
      - joint_name: wrist_1_joint
        position: -2.004815070080748
      - joint_name: wrist_2_joint
        position: -1.568549550544333
      - position: -0.2206426219836176
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
group_name: manipulator
num_planning_attempts: 2