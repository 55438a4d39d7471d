group_name: manipulator
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: 1.507895133594758
        joint_name: shoulder_pan_joint
      - position: -0.08628915456000619
        joint_name: shoulder_lift_joint
      - position: -1.04882866110224
        joint_name: elbow_joint
      - position: -2.001723339426666
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.776471857795533
      - position: -0.002801084524492922
        joint_name: wrist_3_joint
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0