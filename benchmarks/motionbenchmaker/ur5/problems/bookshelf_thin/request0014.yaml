allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: manipulator
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 1.643219833972984
      - joint_name: shoulder_lift_joint
        position: -0.08548270986917639
      - joint_name: elbow_joint
        position: -1.065069309703866
      - joint_name: wrist_1_joint
        position: -1.984028297638074
      - position: -1.721204897583347
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.007120484813648745
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]