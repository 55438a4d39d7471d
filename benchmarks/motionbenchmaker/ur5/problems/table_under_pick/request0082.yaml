allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-2.58386088067225, -2.461165574280318, -1.885134769981483, -1.939246890153427, -1.313895817765994, -3.141045780120307, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
group_name: manipulator
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.702511619981013
      - joint_name: shoulder_lift_joint
        position: -2.148287328530168
      - joint_name: elbow_joint
        position: -1.069619600362484
      - position: -3.067386098424308
        joint_name: wrist_1_joint
      - position: -1.434833343577584
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.141128498363171