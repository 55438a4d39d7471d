goal_constraints:
  - joint_constraints:
      - position: -0.1613172900165223
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.1910680048998365
      - joint_name: elbow_joint
        position: 0.7291212902166606
      - position: -2.114977541136871
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.579084212745807
      - joint_name: wrist_3_joint
        position: -0.01221429533232967
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
group_name: manipulator
num_planning_attempts: 2