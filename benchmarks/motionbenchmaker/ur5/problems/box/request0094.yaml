goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.5963646895590278
      - position: -0.504876323227812
        joint_name: shoulder_lift_joint
      - position: 1.101121774269522
        joint_name: elbow_joint
      - position: -2.165856852511378
        joint_name: wrist_1_joint
      - position: -1.564474591891756
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.1362126189848103
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]