planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.1966141040913073
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.1192478093965478
      - position: 1.109383344465503
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.238559757204834
      - position: 1.967854842421978
        joint_name: wrist_2_joint
      - position: 3.131666320238761
        joint_name: wrist_3_joint
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0