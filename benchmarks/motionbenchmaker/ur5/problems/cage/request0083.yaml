group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.06524221050161787
      - position: -0.2292641640933416
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.8469927604593038
      - position: -2.1899789672843
        joint_name: wrist_1_joint
      - position: -1.580040372870902
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.07701652073158091
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0