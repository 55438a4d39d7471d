allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: -0.1810862252111896
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.002973977077087
      - joint_name: elbow_joint
        position: 2.163823783890741
      - position: -0.1673623642894376
        joint_name: wrist_1_joint
      - position: 0.4926299694049144
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.139919216505072
group_name: manipulator
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0