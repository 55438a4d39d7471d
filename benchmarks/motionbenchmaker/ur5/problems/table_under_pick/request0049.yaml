workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [2.374502930975936, -2.123674778505863, -2.169585418793755, -1.986812387285417, -1.08526956767936, 3.141287457561038, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.248607514109154
      - position: -1.363035541047896
        joint_name: shoulder_lift_joint
      - position: 1.330312097695101
        joint_name: elbow_joint
      - position: 0.03309920049671384
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.569937586892876
      - joint_name: wrist_3_joint
        position: 3.139578136566977
group_name: manipulator
allowed_planning_time: 60
max_acceleration_scaling_factor: 0