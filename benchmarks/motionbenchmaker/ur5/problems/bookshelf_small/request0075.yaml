group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.008200073648527
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.834086144946391
      - joint_name: elbow_joint
        position: 1.598490543878937
      - joint_name: wrist_1_joint
        position: 0.2390987198540404
      - joint_name: wrist_2_joint
        position: 1.033640520836164
      - position: -3.136239704324813
        joint_name: wrist_3_joint
num_planning_attempts: 2