max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: -1.849912413710342
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.515466962713832
      - joint_name: elbow_joint
        position: 1.503416906735188
      - joint_name: wrist_1_joint
        position: -2.131991561213841
      - joint_name: wrist_2_joint
        position: 1.628611199873749
      - position: 0.006986321771489847
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: manipulator