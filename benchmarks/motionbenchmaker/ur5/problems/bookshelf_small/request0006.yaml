start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.161364807995402
      - joint_name: shoulder_lift_joint
        position: -1.378543511333006
      - position: 1.170050272362404
        joint_name: elbow_joint
      - position: 0.2019891560750826
        joint_name: wrist_1_joint
      - position: 0.4002342559175567
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.138968017565091
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator