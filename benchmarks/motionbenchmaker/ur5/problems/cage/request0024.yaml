group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: 0.1210980324170311
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.6326345386729935
      - position: 1.357502067089918
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.30436284299489
      - joint_name: wrist_2_joint
        position: -1.566649485006349
      - position: 0.03290916227990908
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0