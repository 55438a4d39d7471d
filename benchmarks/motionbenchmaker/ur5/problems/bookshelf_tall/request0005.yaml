num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.367796538304608
        joint_name: shoulder_pan_joint
      - position: -1.189383065967589
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 2.394106069830882
      - joint_name: wrist_1_joint
        position: 1.939500802225764
      - joint_name: wrist_2_joint
        position: -1.522193812775084
      - position: 0.009037464270543784
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
group_name: manipulator
max_velocity_scaling_factor: 0