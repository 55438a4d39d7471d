group_name: manipulator
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.1380221754176466
      - position: -0.6625455197062013
        joint_name: shoulder_lift_joint
      - position: 1.319742272711324
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.227273372746284
      - position: -1.563034995200949
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.003384445703812164
allowed_planning_time: 60