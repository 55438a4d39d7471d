goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 1.694961112838729
      - position: -1.247708163070878
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 2.493394584945007
      - position: 1.88801687680041
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.839030179164898
      - joint_name: wrist_3_joint
        position: 0.001464230086975743
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]