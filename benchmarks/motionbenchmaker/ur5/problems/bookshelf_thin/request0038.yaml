start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -3.103088743476974
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.014117082940953
      - joint_name: elbow_joint
        position: -1.117167146758661
      - joint_name: wrist_1_joint
        position: -0.01284750876724947
      - joint_name: wrist_2_joint
        position: 0.8142898676299893
      - position: 0.006375885724576703
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]