max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.856851947900445
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.317876865412527
      - joint_name: elbow_joint
        position: -1.459102385269357
      - position: -0.9387899304809121
        joint_name: wrist_1_joint
      - position: 1.570463065930234
        joint_name: wrist_2_joint
      - position: 0.06453876270650372
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
group_name: manipulator
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]