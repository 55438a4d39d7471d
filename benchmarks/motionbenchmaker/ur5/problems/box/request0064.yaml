start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: manipulator
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.186376507056882
        joint_name: shoulder_pan_joint
      - position: -0.1741084738860762
        joint_name: shoulder_lift_joint
      - position: 0.3666703199906329
        joint_name: elbow_joint
      - position: -1.761512436289723
        joint_name: wrist_1_joint
      - position: -1.564906906476202
        joint_name: wrist_2_joint
      - position: -0.2292598979949093
        joint_name: wrist_3_joint