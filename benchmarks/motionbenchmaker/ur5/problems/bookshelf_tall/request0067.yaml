planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: -0.9286197650820029
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.127327282445364
      - joint_name: elbow_joint
        position: -2.027592523886053
      - joint_name: wrist_1_joint
        position: 1.01251798378865
      - position: 0.890854094970325
        joint_name: wrist_2_joint
      - position: -0.0005513119947147137
        joint_name: wrist_3_joint
num_planning_attempts: 2