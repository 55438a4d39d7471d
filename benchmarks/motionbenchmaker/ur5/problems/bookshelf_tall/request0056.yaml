planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
group_name: manipulator
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 1.479679426167364
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.363817340094591
      - joint_name: elbow_joint
        position: -2.04545647589048
      - position: -1.870297216922965
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.84753969039786
      - joint_name: wrist_3_joint
        position: 3.139484593335745