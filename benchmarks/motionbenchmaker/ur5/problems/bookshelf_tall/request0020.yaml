max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.8829777458500937
      - joint_name: shoulder_lift_joint
        position: -1.211534522394297
      - joint_name: elbow_joint
        position: 2.435470920095115
      - joint_name: wrist_1_joint
        position: 1.9166019670023
      - position: -1.135409535740144
        joint_name: wrist_2_joint
      - position: -0.009160380711995889
        joint_name: wrist_3_joint
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
group_name: manipulator
planner_id: BKPIECEGood