max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: -1.242781235009151
        joint_name: shoulder_pan_joint
      - position: -0.5178137204994919
        joint_name: shoulder_lift_joint
      - position: 1.838949172738826
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.319627263467881
      - joint_name: wrist_2_joint
        position: 1.078815049987279
      - joint_name: wrist_3_joint
        position: 3.138546268106591
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0