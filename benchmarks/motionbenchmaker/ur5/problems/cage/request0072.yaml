goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2124891950628361
      - position: -0.3898339471716339
        joint_name: shoulder_lift_joint
      - position: 0.9768712206378612
        joint_name: elbow_joint
      - position: -2.158237679399778
        joint_name: wrist_1_joint
      - position: -1.573530977748704
        joint_name: wrist_2_joint
      - position: 0.04464054769632649
        joint_name: wrist_3_joint
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: manipulator
num_planning_attempts: 2
max_acceleration_scaling_factor: 0