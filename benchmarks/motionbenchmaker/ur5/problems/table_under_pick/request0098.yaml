goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.8887387073461646
      - position: -0.7730407455482393
        joint_name: shoulder_lift_joint
      - position: 0.6849468834367169
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.08581112355789933
      - position: 1.325736666875522
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.140378289561514
start_state:
  joint_state:
    position: [2.656467302676412, -2.946569114203231, -1.391931208324266, 1.196427403872497, 1.414520745921497, 0.0008158034903013942, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60