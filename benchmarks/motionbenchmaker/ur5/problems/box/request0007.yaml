allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
group_name: manipulator
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.500413350465441
      - position: -0.6104870510472017
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.452339126295502
      - position: -2.413786105737643
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.563371987245525
      - joint_name: wrist_3_joint
        position: -0.2301821747303668
num_planning_attempts: 2