group_name: manipulator
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.147019668796976
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.6566045587627813
      - position: 1.24018555886571
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.155693360253695
      - position: -1.572332826420201
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.09910924093463737
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood