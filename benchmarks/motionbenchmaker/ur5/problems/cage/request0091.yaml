allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -2.431449110098071
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.52944954717145
      - position: -1.262176271360687
        joint_name: elbow_joint
      - position: -0.9305201425929881
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.571532254221487
      - position: 0.220145568482049
        joint_name: wrist_3_joint
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
group_name: manipulator
max_acceleration_scaling_factor: 0