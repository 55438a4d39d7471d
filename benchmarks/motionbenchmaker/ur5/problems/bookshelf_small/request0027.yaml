max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.07428039217086
      - joint_name: shoulder_lift_joint
        position: -1.87542862582778
      - position: 2.576227206395693
        joint_name: elbow_joint
      - position: -0.7094416766880612
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.621337880384229
      - position: 3.137859693126016
        joint_name: wrist_3_joint
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator
planner_id: BKPIECEGood