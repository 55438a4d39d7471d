allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.3686095807352066
      - position: -0.4235254824406706
        joint_name: shoulder_lift_joint
      - position: 1.241166007534778
        joint_name: elbow_joint
      - position: -2.38890042563142
        joint_name: wrist_1_joint
      - position: -1.571168608493018
        joint_name: wrist_2_joint
      - position: -0.07989789608445319
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0