workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-2.679293000058693, -2.614565821541284, -1.650338015737916, 1.121375190784546, 1.258009199498375, 0.00312325900958746, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.637616566420738
      - joint_name: shoulder_lift_joint
        position: -2.790038255413415
      - joint_name: elbow_joint
        position: 0.638969525995575
      - joint_name: wrist_1_joint
        position: 2.149717775977769
      - joint_name: wrist_2_joint
        position: -1.215953202609942
      - joint_name: wrist_3_joint
        position: 3.139080035842877
planner_id: BKPIECEGood
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0