allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.720775688035021
      - joint_name: shoulder_lift_joint
        position: -2.039217045210838
      - joint_name: elbow_joint
        position: -1.076346258796687
      - joint_name: wrist_1_joint
        position: 3.112659186099896
      - joint_name: wrist_2_joint
        position: -1.496191709436749
      - joint_name: wrist_3_joint
        position: -3.140630070479924
max_acceleration_scaling_factor: 0
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0.09409431661282852, -0.7984066476165428, 1.848283154626577, -1.050639857372531, 1.319057840223553, -3.140346933998849, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood