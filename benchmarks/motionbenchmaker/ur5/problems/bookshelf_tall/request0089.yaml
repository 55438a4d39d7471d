max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2510716477601443
      - position: -0.7499345833183677
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.9905730409914
      - position: -1.262981966387119
        joint_name: wrist_1_joint
      - position: 0.4268099975477289
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.122743112085062
group_name: manipulator
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2