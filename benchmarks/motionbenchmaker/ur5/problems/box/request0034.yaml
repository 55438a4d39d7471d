max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.5603423590226638
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.4789633303410056
      - joint_name: elbow_joint
        position: 0.9455599188925625
      - position: -2.033644961659438
        joint_name: wrist_1_joint
      - position: -1.582597827558714
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.3407677010426607
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: manipulator
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]