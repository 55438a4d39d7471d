num_planning_attempts: 2
group_name: manipulator
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [-0.5641934453524966, -0.5589186544263427, 1.742106796171333, -1.182872679098642, 1.30686437504962, -3.140356693260632, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.4934212093561555
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.8849656416288385
      - position: 0.9916458400349244
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -0.1073701590532106
      - joint_name: wrist_2_joint
        position: 1.374470751322484
      - joint_name: wrist_3_joint
        position: -3.140286853148468
allowed_planning_time: 60