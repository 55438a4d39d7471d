group_name: manipulator
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -0.5932760667485208
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.5409219680118096
      - position: -0.7310462401483004
        joint_name: elbow_joint
      - position: -1.869812805145044
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -2.38790232826522
      - position: 0.001638145409698101
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0