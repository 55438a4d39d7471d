allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
group_name: manipulator
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -3.098117297259273
      - position: -2.084684932576426
        joint_name: shoulder_lift_joint
      - position: -1.888972325986501
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.308359585069033
      - joint_name: wrist_2_joint
        position: -1.18569402592988
      - position: 3.132320118078772
        joint_name: wrist_3_joint
planner_id: BKPIECEGood