start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
group_name: manipulator
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 0.2637444287616406
        joint_name: shoulder_pan_joint
      - position: -0.7951394811741318
        joint_name: shoulder_lift_joint
      - position: -0.8602950282728862
        joint_name: elbow_joint
      - position: 1.646736199620458
        joint_name: wrist_1_joint
      - position: 1.894038405566571
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.140894469250645
max_velocity_scaling_factor: 0