max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.740595752837938
        joint_name: shoulder_pan_joint
      - position: -1.905308044231708
        joint_name: shoulder_lift_joint
      - position: -1.238084317881195
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 3.141187453547658
      - joint_name: wrist_2_joint
        position: -1.382088542932556
      - joint_name: wrist_3_joint
        position: -3.139793404930723
planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.039501354096414, -0.9326352007183802, 2.134261503976801, -1.201645713477526, 1.396082940264485, -3.139127263999936, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
allowed_planning_time: 60