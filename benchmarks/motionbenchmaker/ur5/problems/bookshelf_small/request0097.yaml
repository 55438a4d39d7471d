max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.3583230260444115
      - joint_name: shoulder_lift_joint
        position: -1.95809022825657
      - joint_name: elbow_joint
        position: 1.054392003217415
      - joint_name: wrist_1_joint
        position: 0.9039226298021813
      - joint_name: wrist_2_joint
        position: 1.132384398760304
      - position: 3.136585390121473
        joint_name: wrist_3_joint
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0