max_velocity_scaling_factor: 0
group_name: manipulator
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.9005515930533601
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.4925178650843716
      - position: -0.1680549996735165
        joint_name: elbow_joint
      - position: 0.6627065960210744
        joint_name: wrist_1_joint
      - position: 1.446756587047834
        joint_name: wrist_2_joint
      - position: 3.138912417250635
        joint_name: wrist_3_joint
start_state:
  joint_state:
    position: [2.586024126547147, -2.331851453575597, -1.647669026053996, -2.300997282461228, -1.35115058520969, 3.139237713890574, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
max_acceleration_scaling_factor: 0