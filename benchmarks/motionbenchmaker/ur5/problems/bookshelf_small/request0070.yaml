max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.050375373056762
        joint_name: shoulder_pan_joint
      - position: -1.757311462756069
        joint_name: shoulder_lift_joint
      - position: -1.795258272476421
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.389334205677361
      - position: 0.1804656252992315
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.02280385873663501
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]