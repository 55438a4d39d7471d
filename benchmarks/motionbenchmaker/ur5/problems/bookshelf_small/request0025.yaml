max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.212344248771986
        joint_name: shoulder_pan_joint
      - position: 0.1129271780965542
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -2.044187489530174
      - position: -1.240656140499699
        joint_name: wrist_1_joint
      - position: -0.1650753215101299
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.03112549252427516
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: manipulator