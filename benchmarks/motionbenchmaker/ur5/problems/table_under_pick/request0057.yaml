num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 1.933772202640973
      - position: -2.211320731782108
        joint_name: shoulder_lift_joint
      - position: -1.045516593513929
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -3.025546984749706
      - position: -1.43843970309109
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.139040700650404
max_acceleration_scaling_factor: 0
group_name: manipulator
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.915668615998071, -3.008060208483049, -1.407666788111757, 1.274020947604723, 1.455715476285045, -0.001702980546547346, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood