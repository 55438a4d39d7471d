workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [2.27204041235849, -2.514686391546644, -1.691656131969109, -2.076794956575957, -1.237217096655689, 3.138749484719826, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
group_name: manipulator
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 2.157595377971614
        joint_name: shoulder_pan_joint
      - position: -2.137156299341807
        joint_name: shoulder_lift_joint
      - position: -1.074555660017769
        joint_name: elbow_joint
      - position: -3.069696021514611
        joint_name: wrist_1_joint
      - position: -1.348649454626607
        joint_name: wrist_2_joint
      - position: 3.140765380794334
        joint_name: wrist_3_joint