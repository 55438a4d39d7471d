group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: -0.3674734121753159
        joint_name: shoulder_pan_joint
      - position: 0.1091649200551554
        joint_name: shoulder_lift_joint
      - position: -1.816276764386396
        joint_name: elbow_joint
      - position: -1.441863544797455
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -0.4671938379554797
      - position: 0.00125395695986263
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2