num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: -1.584976614247361
        joint_name: shoulder_pan_joint
      - position: -0.5228753365578893
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.207706438294084
      - joint_name: wrist_1_joint
        position: -2.260104230001885
      - joint_name: wrist_2_joint
        position: -1.570695791946056
      - joint_name: wrist_3_joint
        position: -0.1014054810985866