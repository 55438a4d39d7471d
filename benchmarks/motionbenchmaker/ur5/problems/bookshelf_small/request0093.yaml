num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: 0.7883927018173135
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.390878310785672
      - position: -1.169998097900663
        joint_name: elbow_joint
      - position: -1.578840467300201
        joint_name: wrist_1_joint
      - position: -2.199876885728558
        joint_name: wrist_2_joint
      - position: -0.005576293740818035
        joint_name: wrist_3_joint
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: manipulator
max_velocity_scaling_factor: 0
allowed_planning_time: 60