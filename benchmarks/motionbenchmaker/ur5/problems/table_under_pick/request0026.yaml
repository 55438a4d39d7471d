max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 2.930314640277534
        joint_name: shoulder_pan_joint
      - position: -1.916523718075744
        joint_name: shoulder_lift_joint
      - position: -1.317672727819501
        joint_name: elbow_joint
      - position: -3.050347759506353
        joint_name: wrist_1_joint
      - position: -1.206888267651942
        joint_name: wrist_2_joint
      - position: 3.140309244173789
        joint_name: wrist_3_joint
group_name: manipulator
start_state:
  joint_state:
    position: [3.00757084947247, -2.350101269542138, -1.979103405234614, -1.954475084768419, -1.128297833150573, -3.138850431681445, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2