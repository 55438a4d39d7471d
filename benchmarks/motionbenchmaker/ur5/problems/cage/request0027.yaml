goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.1569806639529028
      - position: -0.1173623618158379
        joint_name: shoulder_lift_joint
      - position: 0.6049575368565315
        joint_name: elbow_joint
      - position: -2.055086004744211
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.564238357969607
      - position: 0.04392024686528845
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: manipulator
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]