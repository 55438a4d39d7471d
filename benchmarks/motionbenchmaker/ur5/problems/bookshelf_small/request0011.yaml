max_acceleration_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.4202964716136367
        joint_name: shoulder_pan_joint
      - position: -1.770119490601796
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -2.051395492321864
      - joint_name: wrist_1_joint
        position: 0.6546725521929279
      - position: 0.2181449178704117
        joint_name: wrist_2_joint
      - position: 0.03033039410833709
        joint_name: wrist_3_joint
allowed_planning_time: 60