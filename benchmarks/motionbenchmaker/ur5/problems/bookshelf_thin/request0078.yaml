planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.06864824394984
        joint_name: shoulder_pan_joint
      - position: -2.614735780570511
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.487584489783256
      - joint_name: wrist_1_joint
        position: 0.9690172040629734
      - joint_name: wrist_2_joint
        position: 0.9625272195519017
      - joint_name: wrist_3_joint
        position: 0.001778855165324063
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""