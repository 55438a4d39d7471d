start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: manipulator
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.392965915695085
        joint_name: shoulder_pan_joint
      - position: -0.3659606892302527
        joint_name: shoulder_lift_joint
      - position: 0.8269952075092608
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.033816377888842
      - position: -1.577028891649894
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.07292469842005614