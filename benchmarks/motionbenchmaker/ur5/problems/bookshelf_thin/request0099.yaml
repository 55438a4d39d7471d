num_planning_attempts: 2
allowed_planning_time: 60
group_name: manipulator
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.6142674166619474
        joint_name: shoulder_pan_joint
      - position: -1.275500813976229
        joint_name: shoulder_lift_joint
      - position: 1.308052415136382
        joint_name: elbow_joint
      - position: 3.1084974626513
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.522377669391301
      - joint_name: wrist_3_joint
        position: -0.009331218776975434
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0