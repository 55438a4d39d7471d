workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 0.964183627477912
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.984846463326798
      - joint_name: elbow_joint
        position: 0.7595573093835057
      - joint_name: wrist_1_joint
        position: 0.2271064632999153
      - position: 1.304156281692384
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.139312896576266
start_state:
  joint_state:
    position: [0.8989066646934013, -0.9257707224136312, 1.894545886122653, -0.9718901288616411, 1.241113722330061, -3.141428654835263, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: manipulator
max_acceleration_scaling_factor: 0