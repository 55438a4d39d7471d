max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [-0.3524892388074836, -1.052680689709844, 2.245493783779156, -1.189770895772172, 1.182770342305886, -3.141570915590381, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: manipulator
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.1743574696292629
      - joint_name: shoulder_lift_joint
        position: -1.327775429333655
      - position: 1.284126095667937
        joint_name: elbow_joint
      - position: 0.04541948528496829
        joint_name: wrist_1_joint
      - position: 1.357428894200869
        joint_name: wrist_2_joint
      - position: 3.139238195452138
        joint_name: wrist_3_joint