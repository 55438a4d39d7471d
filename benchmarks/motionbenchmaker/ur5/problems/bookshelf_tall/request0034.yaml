goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 1.055135545108824
      - joint_name: shoulder_lift_joint
        position: -1.172104249267499
      - position: 2.358246048621023
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 1.965634010133378
      - joint_name: wrist_2_joint
        position: -1.947801893549654
      - position: 0.01241384973517284
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]