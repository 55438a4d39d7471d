max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [-1.198659020987477, -0.8874125154091386, 1.894691573275031, -1.005121411937466, 1.468254630220205, 3.1388851809442, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
group_name: manipulator
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.123056208412634
      - joint_name: shoulder_lift_joint
        position: -0.970076398709269
      - position: 0.7845973465978511
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.1873176729112113
      - joint_name: wrist_2_joint
        position: 1.547247979600511
      - joint_name: wrist_3_joint
        position: -3.139296526160248
planner_id: BKPIECEGood