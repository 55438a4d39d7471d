planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-0.1798108754319654, -0.7324156325361569, 1.761213437927425, -1.027038524113637, 1.203670238696331, 3.141380487793983, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.897805333126826
      - position: -2.011253523401549
        joint_name: shoulder_lift_joint
      - position: -1.159601983206589
        joint_name: elbow_joint
      - position: -3.111512902271075
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.515342130099156
      - position: 3.139576249009985
        joint_name: wrist_3_joint
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: manipulator