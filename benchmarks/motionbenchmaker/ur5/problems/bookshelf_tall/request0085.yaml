group_name: manipulator
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -0.957187810553486
        joint_name: shoulder_pan_joint
      - position: -1.114911041602728
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.7406860719933359
      - joint_name: wrist_1_joint
        position: 0.4298443153723127
      - position: 0.1790622277723521
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.094192293498329
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0