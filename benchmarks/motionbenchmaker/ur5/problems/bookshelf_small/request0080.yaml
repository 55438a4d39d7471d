num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.3996260222911433
      - position: -1.948631059435841
        joint_name: shoulder_lift_joint
      - position: 2.078032950279927
        joint_name: elbow_joint
      - position: -0.1770175632708611
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 0.2001649582581472
      - joint_name: wrist_3_joint
        position: -3.091564092271623
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: manipulator