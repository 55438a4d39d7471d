num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -0.3963289373542108
        joint_name: shoulder_pan_joint
      - position: -1.304402703748574
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.329967187948961
      - position: -0.02819217978537231
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.525899966010125
      - joint_name: wrist_3_joint
        position: 3.141265533391199
start_state:
  joint_state:
    position: [-0.4144524586121386, -0.913792309000317, 2.085413634630246, -1.17302661911401, 1.503338483993151, 3.139990363378125, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: manipulator
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood