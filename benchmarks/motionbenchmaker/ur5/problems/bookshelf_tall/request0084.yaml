goal_constraints:
  - joint_constraints:
      - position: -0.5916357000807172
        joint_name: shoulder_pan_joint
      - position: -1.569662919594966
        joint_name: shoulder_lift_joint
      - position: 1.330032155711291
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.2532746911926388
      - position: 0.8010700158038453
        joint_name: wrist_2_joint
      - position: 3.133807292243393
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
group_name: manipulator
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]