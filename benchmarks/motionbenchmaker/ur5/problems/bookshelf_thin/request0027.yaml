max_acceleration_scaling_factor: 0
group_name: manipulator
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2899804372839297
      - joint_name: shoulder_lift_joint
        position: -1.219233194433146
      - joint_name: elbow_joint
        position: 1.395937814473407
      - position: -0.1804487426434431
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 0.7359610470460893
      - joint_name: wrist_3_joint
        position: 3.138828222025309
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]