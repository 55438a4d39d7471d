planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.47076128913147
      - joint_name: shoulder_lift_joint
        position: -1.997019947383822
      - joint_name: elbow_joint
        position: -1.083448452337999
      - joint_name: wrist_1_joint
        position: 3.078977324599563
      - joint_name: wrist_2_joint
        position: -1.258473135943881
      - position: -3.139429612056271
        joint_name: wrist_3_joint
allowed_planning_time: 60
start_state:
  joint_state:
    position: [-1.517530275941879, -2.722759407029867, -1.704546570331028, 1.287237752384368, 1.305876027136955, -0.002447218156275283, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]