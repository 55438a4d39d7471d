planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.315260770730305
      - position: -2.103093927634125
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.17395275149741
      - joint_name: wrist_1_joint
        position: -3.007773409277506
      - joint_name: wrist_2_joint
        position: -1.323285665877233
      - joint_name: wrist_3_joint
        position: 3.140519808386534
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [-2.360459855168304, -2.542267283138798, -1.711016772124144, -2.030655450461122, -1.368675727378162, 3.139588827546838, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0