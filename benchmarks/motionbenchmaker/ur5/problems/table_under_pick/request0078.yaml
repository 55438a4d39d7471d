max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.312465518658253
      - position: -1.344082086087142
        joint_name: shoulder_lift_joint
      - position: 1.212590573008268
        joint_name: elbow_joint
      - position: 0.1316958833140334
        joint_name: wrist_1_joint
      - position: 1.2716368948538
        joint_name: wrist_2_joint
      - position: -3.14151729055381
        joint_name: wrist_3_joint
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-1.435476989936209, -1.164194272369949, 2.264855298707404, -1.099956451411167, 1.14654263511492, -3.139836023576088, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
group_name: manipulator
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]