max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2782969640697713
      - position: -0.8073828199033677
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.502045515540971
      - position: -2.264004864460231
        joint_name: wrist_1_joint
      - position: -1.560983245072887
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.03981417285454275
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
allowed_planning_time: 60
group_name: manipulator
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2