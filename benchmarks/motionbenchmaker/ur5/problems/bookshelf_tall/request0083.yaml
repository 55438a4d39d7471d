allowed_planning_time: 60
group_name: manipulator
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.1719519119343202
        joint_name: shoulder_pan_joint
      - position: -1.478753024021219
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 2.027031552543687
      - position: -0.5574565717318652
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.86213843458537
      - position: 3.138234556423134
        joint_name: wrist_3_joint
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0