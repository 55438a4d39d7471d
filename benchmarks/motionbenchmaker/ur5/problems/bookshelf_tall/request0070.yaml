planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -1.503953555559576
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.5121253135725862
      - joint_name: elbow_joint
        position: 1.349826824681566
      - position: -0.8607316074476262
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 0.2365368422347226
      - position: -3.124768647408694
        joint_name: wrist_3_joint
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
group_name: manipulator
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0