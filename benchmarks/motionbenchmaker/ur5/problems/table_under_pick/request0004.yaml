start_state:
  joint_state:
    position: [0.7249996788696177, -0.8964555954454764, 2.007159670521451, -1.110110084016545, 1.065419498719931, -3.140799720296898, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.8320100817213902
      - joint_name: shoulder_lift_joint
        position: -1.209165267490831
      - position: 1.189326513969169
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.01728649163334657
      - position: 1.176404866375442
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.13798339620088
num_planning_attempts: 2
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]