group_name: manipulator
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2565111388814146
      - position: -0.7573208684469674
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.42186345104125
      - joint_name: wrist_1_joint
        position: -2.237527963468775
      - position: -1.566722240351088
        joint_name: wrist_2_joint
      - position: -0.2441891738795886
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0