allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.813501491042473
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.012563269097331
      - joint_name: elbow_joint
        position: -1.11719217823585
      - position: -0.006687730068611901
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 0.9417100858784558
      - position: 0.001661578876909755
        joint_name: wrist_3_joint
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: manipulator