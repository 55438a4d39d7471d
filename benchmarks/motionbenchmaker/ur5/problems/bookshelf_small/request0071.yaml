max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
group_name: manipulator
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.299665018584378
        joint_name: shoulder_pan_joint
      - position: -1.949779277839072
        joint_name: shoulder_lift_joint
      - position: -2.286169471921246
        joint_name: elbow_joint
      - position: -2.054887640391956
        joint_name: wrist_1_joint
      - position: -0.6216572686034837
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.136911633816438
allowed_planning_time: 60
max_velocity_scaling_factor: 0