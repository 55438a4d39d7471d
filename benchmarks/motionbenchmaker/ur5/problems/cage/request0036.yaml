max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.0105994735623552
        joint_name: shoulder_pan_joint
      - position: -0.6292233734328366
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.326616986590953
      - position: -2.271474748830944
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.57865024958393
      - position: -0.1807354807889574
        joint_name: wrist_3_joint
group_name: manipulator