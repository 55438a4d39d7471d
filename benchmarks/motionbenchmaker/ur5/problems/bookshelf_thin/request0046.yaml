group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.6782617625904368
      - position: -0.8022375250902415
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.225117968295194
      - position: 2.729276837680485
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -0.8458376913726108
      - joint_name: wrist_3_joint
        position: -0.002917870073635176
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]