group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2935318993176158
      - position: -0.6838753993866457
        joint_name: shoulder_lift_joint
      - position: 1.421005432682606
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.303761954185307
      - joint_name: wrist_2_joint
        position: -1.577346662134015
      - position: -0.137572517922226
        joint_name: wrist_3_joint
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""