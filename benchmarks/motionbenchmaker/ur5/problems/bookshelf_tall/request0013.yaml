num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.509732081220524
        joint_name: shoulder_pan_joint
      - position: -0.3412117139326754
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.483680765080413
      - joint_name: wrist_1_joint
        position: 1.820193229117765
      - position: 1.602096470431014
        joint_name: wrist_2_joint
      - position: -3.135207390684826
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
group_name: manipulator
allowed_planning_time: 60