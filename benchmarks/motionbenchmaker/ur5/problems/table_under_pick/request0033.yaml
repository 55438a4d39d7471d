group_name: manipulator
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0.09476488431583986, -0.9585860910398052, 2.143142754223176, -1.187219556753437, 1.390259738264935, 3.139512355303083, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.02901953062030086
      - joint_name: shoulder_lift_joint
        position: -1.368921612969323
      - joint_name: elbow_joint
        position: 1.386339487124357
      - position: -0.0184874468848017
        joint_name: wrist_1_joint
      - position: 1.322890414170205
        joint_name: wrist_2_joint
      - position: -3.139640874677243
        joint_name: wrist_3_joint
allowed_planning_time: 60
num_planning_attempts: 2