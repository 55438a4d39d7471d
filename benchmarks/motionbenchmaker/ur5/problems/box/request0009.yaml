max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.3493809877587499
      - joint_name: shoulder_lift_joint
        position: -0.7977234011380906
      - joint_name: elbow_joint
        position: 1.432416647877182
      - position: -2.196615978410116
        joint_name: wrist_1_joint
      - position: -1.565512294777291
        joint_name: wrist_2_joint
      - position: 0.1202974028261768
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2