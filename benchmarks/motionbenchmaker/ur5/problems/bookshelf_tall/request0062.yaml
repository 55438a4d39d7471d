goal_constraints:
  - joint_constraints:
      - position: -2.08272285611809
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.66510749553628
      - position: -2.012734076149348
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.615823993610461
      - joint_name: wrist_2_joint
        position: -0.8874796260787386
      - joint_name: wrist_3_joint
        position: -3.130561574081895
group_name: manipulator
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0