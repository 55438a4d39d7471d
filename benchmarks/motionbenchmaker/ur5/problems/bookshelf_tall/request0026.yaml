allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: 0.1093205954025618
        joint_name: shoulder_pan_joint
      - position: -0.2796809144624061
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 2.097455254067218
      - joint_name: wrist_1_joint
        position: 1.330108209761738
      - position: -0.8976824637077102
        joint_name: wrist_2_joint
      - position: -0.01282646627997369
        joint_name: wrist_3_joint
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0