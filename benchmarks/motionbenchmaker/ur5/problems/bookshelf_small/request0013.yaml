start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 3.001445214158711
      - position: -1.61736519229813
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.936471047502385
      - position: -2.715949050743519
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -0.3257654016318873
      - joint_name: wrist_3_joint
        position: 3.124203922633344
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2