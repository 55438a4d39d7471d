num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: manipulator
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 2.622446940543791
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.611583806030739
      - joint_name: elbow_joint
        position: -1.496322786556058
      - position: 0.962903375944045
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.146364718713612
      - joint_name: wrist_3_joint
        position: 0.003488488453044565
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood