group_name: manipulator
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: -0.1652469019552703
        joint_name: shoulder_pan_joint
      - position: -1.560176700497194
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.701184581880703
      - position: 2.988389733264312
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -0.6566422676534283
      - joint_name: wrist_3_joint
        position: 0.003001882137691551
allowed_planning_time: 60
max_acceleration_scaling_factor: 0