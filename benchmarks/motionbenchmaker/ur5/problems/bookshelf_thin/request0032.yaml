start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.127584252083466
      - joint_name: shoulder_lift_joint
        position: -0.08466160854586087
      - joint_name: elbow_joint
        position: -0.7756782061900526
      - position: 0.8592538642443985
        joint_name: wrist_1_joint
      - position: 0.9892355409654439
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.139425669453961
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60