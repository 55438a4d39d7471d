group_name: manipulator
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2594750308189087
      - position: -1.499714320611541
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.341398399012472
      - joint_name: wrist_1_joint
        position: -2.997516321828026
      - position: -2.391639530441652
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.01017553586985524
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]