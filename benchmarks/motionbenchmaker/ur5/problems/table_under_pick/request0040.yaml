start_state:
  joint_state:
    position: [-2.172141961288889, -2.801005402357323, -1.501922469615738, 1.161485112366872, 1.372424082062935, -0.002948215553413956, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.5729340287096177
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.9026429415159567
      - joint_name: elbow_joint
        position: 0.7417467312165174
      - position: 0.1612012853925244
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.375813678385664
      - joint_name: wrist_3_joint
        position: -3.139096117618306
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator