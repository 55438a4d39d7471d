allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.2587367483925403
      - joint_name: shoulder_lift_joint
        position: -0.2649653647908317
      - position: 0.9238580174580253
        joint_name: elbow_joint
      - position: -2.225598491198098
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.578193184185521
      - position: -0.1902542379658216
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: manipulator
planner_id: BKPIECEGood