workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: manipulator
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -0.04518071684645123
        joint_name: shoulder_pan_joint
      - position: -0.8383606475985672
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 2.333887692316659
      - joint_name: wrist_1_joint
        position: -1.466982403145193
      - joint_name: wrist_2_joint
        position: 0.2722616865400266
      - joint_name: wrist_3_joint
        position: 3.119907700030601
max_velocity_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0