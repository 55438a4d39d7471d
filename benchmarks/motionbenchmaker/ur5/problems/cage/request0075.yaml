workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.1474779811421817
      - position: -0.4643313583980879
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.159551878169936
      - position: -2.257689547912148
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.563986382129199
      - position: -0.1118314241222946
        joint_name: wrist_3_joint
group_name: manipulator
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]