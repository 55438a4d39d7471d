allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-0.212746809780371, -0.7971760934458386, 1.828492268825688, -1.028843759209369, 1.329767374487696, 3.138194529543045, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.1052558512324493
        joint_name: shoulder_pan_joint
      - position: -1.054948012316785
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.9973183542558441
      - position: 0.05780614520688157
        joint_name: wrist_1_joint
      - position: 1.438919833198165
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.14159265