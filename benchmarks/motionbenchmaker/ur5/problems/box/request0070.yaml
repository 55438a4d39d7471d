goal_constraints:
  - joint_constraints:
      - position: -1.207820894254487
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.635602023525553
      - joint_name: elbow_joint
        position: 1.294151675335294
      - joint_name: wrist_1_joint
        position: -2.232850347042307
      - position: -1.579285698599023
        joint_name: wrist_2_joint
      - position: 0.01068370087286806
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0