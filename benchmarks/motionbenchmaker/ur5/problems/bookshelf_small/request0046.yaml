workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -0.4773048285100482
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.94605928208955
      - position: 1.962954814566901
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -0.008000879490981647
      - position: 2.043399492912249
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.1348162754853
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
group_name: manipulator
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0