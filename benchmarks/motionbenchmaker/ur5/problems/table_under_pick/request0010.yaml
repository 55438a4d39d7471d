num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0.1416043099346603, -0.7592024627030459, 1.973268438337185, -1.215866824311079, 1.445630194304165, 3.139592195049993, 0, 0, 0, 0, 0, 0]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.06905666722495189
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.311860014818655
      - position: 1.467252328969406
        joint_name: elbow_joint
      - position: -0.1560729380238086
        joint_name: wrist_1_joint
      - position: 1.371856918285618
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.140597794662675
group_name: manipulator
planner_id: BKPIECEGood