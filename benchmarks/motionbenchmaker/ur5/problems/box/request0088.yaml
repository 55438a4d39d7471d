allowed_planning_time: 60
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.6330991652054198
      - joint_name: shoulder_lift_joint
        position: -0.7759237453329075
      - position: 1.500671321986238
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.288104112607403
      - joint_name: wrist_2_joint
        position: -1.574655357550996
      - joint_name: wrist_3_joint
        position: -0.1196257916102968
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood