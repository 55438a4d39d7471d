max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.345634172783929
      - position: -0.8519613332555581
        joint_name: shoulder_lift_joint
      - position: 1.662365018029442
        joint_name: elbow_joint
      - position: 2.351701692677652
        joint_name: wrist_1_joint
      - position: -0.4241043085943526
        joint_name: wrist_2_joint
      - position: -0.009549346731129085
        joint_name: wrist_3_joint
allowed_planning_time: 60
group_name: manipulator