num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: 1.450465795492534
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.941953790111817
      - joint_name: elbow_joint
        position: -1.907884885426819
      - joint_name: wrist_1_joint
        position: 0.7006020962789075
      - position: 1.706087301098886
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.006612020107450285
allowed_planning_time: 60