max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: manipulator
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: 1.995994920683884
        joint_name: shoulder_pan_joint
      - position: -1.65336471406298
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.828458885367838
      - joint_name: wrist_1_joint
        position: 2.957705612323442
      - joint_name: wrist_2_joint
        position: -2.443456138448633
      - position: -0.00489139388575233
        joint_name: wrist_3_joint
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""