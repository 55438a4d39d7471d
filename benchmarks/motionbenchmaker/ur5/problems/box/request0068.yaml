goal_constraints:
  - joint_constraints:
      - position: -0.3508646668098535
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.2303566254496167
      - joint_name: elbow_joint
        position: 0.7449552507025002
      - position: -2.094139743889951
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.567677895795859
      - joint_name: wrist_3_joint
        position: 0.01467642164567149
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
allowed_planning_time: 60
group_name: manipulator
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
num_planning_attempts: 2