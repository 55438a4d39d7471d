goal_constraints:
  - joint_constraints:
      - position: 0.1270555284148289
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.49625899211098
      - joint_name: elbow_joint
        position: 0.8388720855983814
      - joint_name: wrist_1_joint
        position: -1.910169937151471
      - joint_name: wrist_2_joint
        position: -1.564941641727793
      - position: -0.2777294450439781
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0