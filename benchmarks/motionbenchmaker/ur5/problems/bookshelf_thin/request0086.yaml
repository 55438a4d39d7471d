num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.1860266803748831
      - position: -1.016243487771794
        joint_name: shoulder_lift_joint
      - position: 1.105269745321764
        joint_name: elbow_joint
      - position: -0.08949295934378675
        joint_name: wrist_1_joint
      - position: 0.8664719180909091
        joint_name: wrist_2_joint
      - position: -3.140925802915662
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: manipulator