max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.07954079972410656
      - position: -1.567524914405284
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.8029127837741
      - joint_name: wrist_1_joint
        position: 2.911534396629884
      - joint_name: wrist_2_joint
        position: -1.92107390286765
      - joint_name: wrist_3_joint
        position: 0.003532809980471619
group_name: manipulator
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]