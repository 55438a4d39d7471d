planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: manipulator
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [-1.373224840633172, -1.163853246558568, 2.286354666176474, -1.12482175441013, 1.161813126969339, -3.137748396433318, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: -1.307936502143056
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.383677935551668
      - joint_name: elbow_joint
        position: 1.270534130622342
      - position: 0.1122039636658993
        joint_name: wrist_1_joint
      - position: 1.22676428512864
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.141161131191903
max_acceleration_scaling_factor: 0
num_planning_attempts: 2