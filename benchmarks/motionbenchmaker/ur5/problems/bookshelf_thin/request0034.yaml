goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.198587445601817
      - position: -0.272095080272288
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.073640550822812
      - joint_name: wrist_1_joint
        position: -0.7994004472423606
      - position: 0.8931489023164683
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.136917091896909
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
group_name: manipulator
max_velocity_scaling_factor: 0