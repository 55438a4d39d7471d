workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.440895039038819
      - joint_name: shoulder_lift_joint
        position: -0.7787859877665215
      - joint_name: elbow_joint
        position: 1.51487488831487
      - joint_name: wrist_1_joint
        position: -2.314752669834856
      - joint_name: wrist_2_joint
        position: -1.562360212965965
      - position: -0.1718279166925156
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0