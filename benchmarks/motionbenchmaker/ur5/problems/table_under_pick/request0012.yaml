group_name: manipulator
start_state:
  joint_state:
    position: [-0.04415670374673256, -0.4030447359622594, 1.633850594136484, 1.910964023326557, -1.285617832096371, 0.0007768954083180909, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.03408441249387139
      - position: -1.0900249797002
        joint_name: shoulder_lift_joint
      - position: 1.001772602277576
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.09041381615938217
      - joint_name: wrist_2_joint
        position: 1.29384536141443
      - position: -3.140431554982991
        joint_name: wrist_3_joint
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0