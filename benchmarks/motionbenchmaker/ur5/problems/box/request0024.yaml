workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.1997118162743734
      - position: -0.07152208106286617
        joint_name: shoulder_lift_joint
      - position: 0.3423181126718312
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.836401935599851
      - joint_name: wrist_2_joint
        position: -1.576428834075006
      - position: -0.3886786645919389
        joint_name: wrist_3_joint
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: manipulator