workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
group_name: manipulator
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 1.096042115184944
      - position: -0.343667046239758
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.9373342025167771
      - joint_name: wrist_1_joint
        position: -2.171511738917811
      - joint_name: wrist_2_joint
        position: -1.568127615788008
      - joint_name: wrist_3_joint
        position: -0.325141461213233
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2