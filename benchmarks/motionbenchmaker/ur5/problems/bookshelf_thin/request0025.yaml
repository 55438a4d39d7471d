num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.095415898178837
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.09567900703942
      - position: 1.951026561748548
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -0.8574017004736489
      - joint_name: wrist_2_joint
        position: 1.718687459729367
      - position: -3.133586740973968
        joint_name: wrist_3_joint
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood