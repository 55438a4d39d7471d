goal_constraints:
  - joint_constraints:
      - position: -1.972882031576948
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.269924918570749
      - position: -0.7385128912060714
        joint_name: elbow_joint
      - position: 3.008261194283473
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.524052193615673
      - joint_name: wrist_3_joint
        position: 3.139414011359959
num_planning_attempts: 2
start_state:
  joint_state:
    position: [-1.877684608309679, -2.423735411194571, -1.703780493644299, -2.157119474648646, -1.432094637483688, -3.139494112647933, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: manipulator