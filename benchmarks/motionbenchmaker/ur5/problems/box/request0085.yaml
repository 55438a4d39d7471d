goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 1.023509258374885
      - joint_name: shoulder_lift_joint
        position: -0.1593267721358062
      - position: 0.6521021198350995
        joint_name: elbow_joint
      - position: -2.071970913111709
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.576011740371168
      - joint_name: wrist_3_joint
        position: -0.2836580308769771
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood