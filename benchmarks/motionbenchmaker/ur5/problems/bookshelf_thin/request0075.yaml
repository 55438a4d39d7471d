goal_constraints:
  - joint_constraints:
      - position: 1.444880410723429
        joint_name: shoulder_pan_joint
      - position: 0.08087664226701634
        joint_name: shoulder_lift_joint
      - position: 1.286697051871474
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.370723961187554
      - position: 1.995884247036866
        joint_name: wrist_2_joint
      - position: -3.138098070533273
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
allowed_planning_time: 60
group_name: manipulator
max_velocity_scaling_factor: 0