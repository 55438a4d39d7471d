planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
group_name: manipulator
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 2.35879394902293
      - position: -1.571044950950134
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.221404167624401
      - joint_name: wrist_1_joint
        position: 2.802242531917713
      - position: -1.975078117660002
        joint_name: wrist_2_joint
      - position: -3.135129381026599
        joint_name: wrist_3_joint
num_planning_attempts: 2