max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: -1.717938695200106
        joint_name: shoulder_pan_joint
      - position: -1.107038992074393
        joint_name: shoulder_lift_joint
      - position: 1.25697966207768
        joint_name: elbow_joint
      - position: -0.1488844953902122
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.362617097894022
      - position: -3.14130367620601
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-1.749954031523753, -0.6386099027414321, 1.782748109794705, -1.146778414331487, 1.331494588888061, -3.1410367595373, 0, 0, 0, 0, 0, 0]
group_name: manipulator
planner_id: BKPIECEGood