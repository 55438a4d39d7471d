workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
group_name: manipulator
planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.780027729801753
        joint_name: shoulder_pan_joint
      - position: -2.1019605980343
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -0.8920378513286844
      - joint_name: wrist_1_joint
        position: 2.991130982430481
      - position: -1.240510218856297
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.139656851793795
start_state:
  joint_state:
    position: [-2.747279261519582, -2.263573377866314, -1.869419690330992, -2.148785211027013, -1.211140137186278, 3.138897292568115, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]