max_velocity_scaling_factor: 0
group_name: manipulator
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -0.4241702189758451
        joint_name: shoulder_pan_joint
      - position: -0.06452241739868485
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.140558753985871
      - joint_name: wrist_1_joint
        position: -1.946187100769789
      - position: -1.891888788269152
        joint_name: wrist_2_joint
      - position: -0.008572256001774177
        joint_name: wrist_3_joint
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]