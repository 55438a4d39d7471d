group_name: manipulator
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: 0.1871405454253361
        joint_name: shoulder_pan_joint
      - position: -1.562599120715457
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 2.071055701541471
      - position: -0.5189844035734175
        joint_name: wrist_1_joint
      - position: 2.159477240332704
        joint_name: wrist_2_joint
      - position: -3.138666529319212
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0