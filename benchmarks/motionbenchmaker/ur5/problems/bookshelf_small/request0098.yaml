max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.543602258412454
      - joint_name: shoulder_lift_joint
        position: -0.3687199965113251
      - joint_name: elbow_joint
        position: -1.0796837828268
      - position: -1.68851327420935
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -0.368117948721889
      - position: -0.009284871367265392
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]