goal_constraints:
  - joint_constraints:
      - position: -0.9812255050236426
        joint_name: shoulder_pan_joint
      - position: -1.057890503915518
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.091153368103447
      - joint_name: wrist_1_joint
        position: -0.03576289670625124
      - joint_name: wrist_2_joint
        position: 1.340156541316906
      - position: -3.141114684941078
        joint_name: wrist_3_joint
group_name: manipulator
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    position: [-0.9937171614311275, -0.6897741372881712, 1.727432184053401, -1.035546933511759, 1.329092519712785, 3.139434658724985, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]