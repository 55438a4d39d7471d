max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.940183563822142
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.073465910598967
      - position: -2.216026659304656
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 1.141337266798981
      - joint_name: wrist_2_joint
        position: 2.331648340270803
      - position: -0.003957501986700966
        joint_name: wrist_3_joint
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60