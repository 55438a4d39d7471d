num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2352028701301637
      - position: 0.100469502296591
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.96716747487647
      - joint_name: wrist_1_joint
        position: -1.292500578471276
      - joint_name: wrist_2_joint
        position: -0.4986825158185418
      - position: 0.01084728008299143
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
group_name: manipulator
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0