goal_constraints:
  - joint_constraints:
      - position: -0.2901002128027489
        joint_name: shoulder_pan_joint
      - position: -1.113712978199612
        joint_name: shoulder_lift_joint
      - position: 0.9799947871660635
        joint_name: elbow_joint
      - position: 0.1331322379079643
        joint_name: wrist_1_joint
      - position: 1.25809996772302
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.139898437649837
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [-0.4044428860413903, -0.9521563019545358, 1.987567189901904, -1.033209925220689, 1.139983155946526, 3.139417095860381, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""