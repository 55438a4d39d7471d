workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-0.3513050441289307, -0.5101002960839434, 1.67935587001306, 1.971788840851886, -1.347310862972825, -0.0002545225901854389, 0, 0, 0, 0, 0, 0]
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -3.107089615393398
        joint_name: shoulder_pan_joint
      - position: -2.292796165255038
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -0.4794507329348248
      - joint_name: wrist_1_joint
        position: 2.775149236193215
      - joint_name: wrist_2_joint
        position: -1.409454181386031
      - position: -3.14133285238755
        joint_name: wrist_3_joint