allowed_planning_time: 60
group_name: manipulator
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.460906085481855
        joint_name: shoulder_pan_joint
      - position: -1.146808956352013
        joint_name: shoulder_lift_joint
      - position: 1.286458552490595
        joint_name: elbow_joint
      - position: 3.016375612496728
        joint_name: wrist_1_joint
      - position: -0.6811061907144306
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.01731604454821755
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]