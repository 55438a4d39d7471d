num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.263157927452809
      - joint_name: shoulder_lift_joint
        position: -0.2124666844536296
      - position: 1.339712670418031
        joint_name: elbow_joint
      - position: 2.000848182552875
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -0.4841461274428191
      - joint_name: wrist_3_joint
        position: 0.01044014754490291
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60