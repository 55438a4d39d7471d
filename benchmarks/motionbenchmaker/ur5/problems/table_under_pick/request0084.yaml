start_state:
  joint_state:
    position: [2.866919314077018, -2.510605978949239, -1.948608151084001, -1.823709922318167, -1.123524896065231, 3.14141026085758, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: -0.77078404150986
        joint_name: shoulder_pan_joint
      - position: -1.195859933924182
        joint_name: shoulder_lift_joint
      - position: 1.452221928078943
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -0.2570788786045991
      - joint_name: wrist_2_joint
        position: 1.525177856891539
      - joint_name: wrist_3_joint
        position: -3.139051639747384
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0