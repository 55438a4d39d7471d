max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -2.37371042715576
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.79576162758024
      - position: -1.048619757055325
        joint_name: elbow_joint
      - position: -0.8624103364229749
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.560582522431754
      - position: 0.3003327937080587
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2