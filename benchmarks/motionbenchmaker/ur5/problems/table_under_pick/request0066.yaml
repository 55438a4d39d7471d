goal_constraints:
  - joint_constraints:
      - position: 0.7405499353570609
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.27898083812451
      - joint_name: elbow_joint
        position: 1.331131624242067
      - joint_name: wrist_1_joint
        position: -0.05378641203397164
      - position: 1.213135169504405
        joint_name: wrist_2_joint
      - position: 3.140924957342503
        joint_name: wrist_3_joint
start_state:
  joint_state:
    position: [0.6200858328613604, -0.8765376418815042, 2.070860473075538, -1.192848804510786, 1.092878824681884, -3.139917067032246, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
group_name: manipulator
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood