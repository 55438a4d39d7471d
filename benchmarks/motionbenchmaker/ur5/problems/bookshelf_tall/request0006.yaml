workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.5823103291774495
      - position: -1.650925579557491
        joint_name: shoulder_lift_joint
      - position: 1.883691755393509
        joint_name: elbow_joint
      - position: 2.91069354608103
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.477051540256586
      - position: -0.007322362568471487
        joint_name: wrist_3_joint
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]