group_name: manipulator
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: -0.005999408136399777
        joint_name: shoulder_pan_joint
      - position: -0.5801512803302883
        joint_name: shoulder_lift_joint
      - position: 1.104271930475879
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.085467057003098
      - position: -1.566501129310779
        joint_name: wrist_2_joint
      - position: 0.005530254946632339
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
allowed_planning_time: 60