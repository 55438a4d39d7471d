start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0.2132644296384598, -1.052555428108599, 2.059721719525688, -1.005437370054568, 1.311926927195415, -3.140285288304832, 0, 0, 0, 0, 0, 0]
allowed_planning_time: 60
planner_id: BKPIECEGood
group_name: manipulator
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.3346248159338139
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.135130828774241
      - position: 0.9374731053032611
        joint_name: elbow_joint
      - position: 0.1962103086442523
        joint_name: wrist_1_joint
      - position: 1.434534285655885
        joint_name: wrist_2_joint
      - position: 3.14070023583476
        joint_name: wrist_3_joint
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2