allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.4041379874185252
        joint_name: shoulder_pan_joint
      - position: -0.9561495776583018
        joint_name: shoulder_lift_joint
      - position: 0.8384464081317473
        joint_name: elbow_joint
      - position: 0.120594339516103
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.388225822217135
      - joint_name: wrist_3_joint
        position: 3.139151866994335
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-0.5059268881836175, -0.7735271995048113, 1.768378092676688, -0.9959410679214585, 1.285920313959861, 3.139983016010974, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
group_name: manipulator
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]