goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 1.458348733849868
      - position: -0.5755372808619998
        joint_name: shoulder_lift_joint
      - position: 1.255523782601785
        joint_name: elbow_joint
      - position: -2.254212078675744
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.573468033305988
      - position: 0.2424044522370457
        joint_name: wrist_3_joint
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
group_name: manipulator
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0