start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.420756748461606, -0.2493127453941809, 1.453185093350922, 1.938323060752864, -1.516375279492194, 0.0007206762572787752, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: 1.357243586455311
        joint_name: shoulder_pan_joint
      - position: -1.011443358346336
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.029738970423935
      - position: -0.01730036448339884
        joint_name: wrist_1_joint
      - position: 1.450571058486943
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.138849513872271
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0