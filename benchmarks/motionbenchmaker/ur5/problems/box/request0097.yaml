max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.2302260348457378
        joint_name: shoulder_pan_joint
      - position: -0.5357542510306855
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.006405844734067
      - position: -2.042852151590446
        joint_name: wrist_1_joint
      - position: -1.579128799166534
        joint_name: wrist_2_joint
      - position: -0.1114673744815442
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
group_name: manipulator