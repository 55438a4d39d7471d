workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.5632382053008556
      - joint_name: shoulder_lift_joint
        position: -0.5894737415692154
      - position: 1.354035108240943
        joint_name: elbow_joint
      - position: -2.330297470741449
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.579105455124229
      - position: -0.2013216331504237
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
num_planning_attempts: 2