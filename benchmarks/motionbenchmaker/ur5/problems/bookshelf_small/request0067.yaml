group_name: manipulator
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.059348917489041
      - position: -2.481160417804714
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.033465259308916
      - joint_name: wrist_1_joint
        position: 1.456646902171379
      - position: -1.033595703942404
        joint_name: wrist_2_joint
      - position: -3.138035921960707
        joint_name: wrist_3_joint
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]