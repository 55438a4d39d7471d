goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.978113746807015
      - joint_name: shoulder_lift_joint
        position: -0.349957498482518
      - position: -1.004266551151349
        joint_name: elbow_joint
      - position: -1.769422229704926
        joint_name: wrist_1_joint
      - position: -0.4943020861599456
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.0139780597986241
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
group_name: manipulator