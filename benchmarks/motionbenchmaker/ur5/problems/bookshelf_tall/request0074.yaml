allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.362209730163037
        joint_name: shoulder_pan_joint
      - position: -0.04704690499607773
        joint_name: shoulder_lift_joint
      - position: 0.8804677979767703
        joint_name: elbow_joint
      - position: 2.304002183264804
        joint_name: wrist_1_joint
      - position: -0.377448676793834
        joint_name: wrist_2_joint
      - position: 0.002425174683163523
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0