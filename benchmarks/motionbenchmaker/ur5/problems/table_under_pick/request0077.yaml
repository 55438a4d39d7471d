allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.578156227721793
      - joint_name: shoulder_lift_joint
        position: -1.088192895069544
      - joint_name: elbow_joint
        position: 1.003951043745207
      - position: 0.08579422941653518
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.382047019234106
      - position: -3.139806716819579
        joint_name: wrist_3_joint
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
group_name: manipulator
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [-1.627414941611385, -0.8644546495483482, 1.907833151414044, -1.043418198004724, 1.330197336089525, 3.140509033602994, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0