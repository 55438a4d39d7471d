allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.6131097617499338
        joint_name: shoulder_pan_joint
      - position: -0.4121260386311592
        joint_name: shoulder_lift_joint
      - position: 1.137868459633719
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.288399139738748
      - position: -1.578771200074109
        joint_name: wrist_2_joint
      - position: -0.133533567662946
        joint_name: wrist_3_joint
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: manipulator
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2