allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2541991658130718
      - position: -0.7803655348306882
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 2.062403117474563
      - joint_name: wrist_1_joint
        position: -1.29245570416275
      - joint_name: wrist_2_joint
        position: 0.4950812684949651
      - position: -3.124962275735688
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: manipulator
max_acceleration_scaling_factor: 0