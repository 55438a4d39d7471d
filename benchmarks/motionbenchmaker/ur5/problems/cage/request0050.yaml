group_name: manipulator
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.04974393031456247
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.599913049680412
      - position: 1.205723071678355
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.171667678575022
      - position: -1.562837866512863
        joint_name: wrist_2_joint
      - position: -0.1750898721231095
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]