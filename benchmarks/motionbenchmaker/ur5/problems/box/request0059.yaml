workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: 0.2449773410963475
        joint_name: shoulder_pan_joint
      - position: -0.4888039226565799
        joint_name: shoulder_lift_joint
      - position: 1.035108418937686
        joint_name: elbow_joint
      - position: -2.114156138629951
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.571674746135028
      - position: -0.11240828613815
        joint_name: wrist_3_joint
num_planning_attempts: 2
allowed_planning_time: 60