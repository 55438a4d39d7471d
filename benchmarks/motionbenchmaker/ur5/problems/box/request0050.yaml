workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.757862915343537
        joint_name: shoulder_pan_joint
      - position: -0.6991581391878202
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.374807925508707
      - joint_name: wrist_1_joint
        position: -2.236794346940551
      - joint_name: wrist_2_joint
        position: -1.568799219342726
      - position: -0.4259437242048445
        joint_name: wrist_3_joint
allowed_planning_time: 60
planner_id: BKPIECEGood