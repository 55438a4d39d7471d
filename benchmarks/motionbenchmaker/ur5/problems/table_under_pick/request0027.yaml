num_planning_attempts: 2
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0.1634599754444387, -0.9696717867497678, 1.940306590050901, -0.9716790661739045, 1.209161578648392, -3.13876410143653, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: -2.538324718304869
        joint_name: shoulder_pan_joint
      - position: -2.069571594491125
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -0.8699502742819143
      - joint_name: wrist_1_joint
        position: 2.938636415627693
      - joint_name: wrist_2_joint
        position: -1.49000114679812
      - joint_name: wrist_3_joint
        position: 3.14159265
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: manipulator
allowed_planning_time: 60
max_acceleration_scaling_factor: 0