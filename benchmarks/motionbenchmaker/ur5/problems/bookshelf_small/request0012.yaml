start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: manipulator
allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.37954749170366
        joint_name: shoulder_pan_joint
      - position: -1.503753738242503
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -2.402672277165334
      - position: 0.7788763781597187
        joint_name: wrist_1_joint
      - position: 0.7489328572800537
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.003327148690621497
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood