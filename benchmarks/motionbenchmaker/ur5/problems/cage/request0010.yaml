group_name: manipulator
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.3511567579740317
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.5664071730858924
      - position: 1.369625621605949
        joint_name: elbow_joint
      - position: -2.380478998948042
        joint_name: wrist_1_joint
      - position: -1.567901330071397
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.02885706606862189
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2