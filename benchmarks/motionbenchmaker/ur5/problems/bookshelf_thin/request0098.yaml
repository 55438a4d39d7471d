workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
group_name: manipulator
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.4929810094520043
      - position: -0.4446322573130773
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.573292155017554
      - position: -1.138814510371029
        joint_name: wrist_1_joint
      - position: 1.05882646990377
        joint_name: wrist_2_joint
      - position: -3.134683107220492
        joint_name: wrist_3_joint
allowed_planning_time: 60