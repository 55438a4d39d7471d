workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: 1.940817696857089
        joint_name: shoulder_pan_joint
      - position: 0.1138264915273842
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.128606222369839
      - joint_name: wrist_1_joint
        position: -1.250812723391595
      - position: 2.144640433033365
        joint_name: wrist_2_joint
      - position: -3.139720550171172
        joint_name: wrist_3_joint
num_planning_attempts: 2
max_velocity_scaling_factor: 0