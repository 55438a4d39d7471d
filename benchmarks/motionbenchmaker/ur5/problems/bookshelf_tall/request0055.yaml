goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.439480224532575
      - position: -1.892196321589038
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 2.389338165136769
      - position: -0.5073444644894304
        joint_name: wrist_1_joint
      - position: 1.233994184706428
        joint_name: wrist_2_joint
      - position: 3.134953424427454
        joint_name: wrist_3_joint
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: manipulator
num_planning_attempts: 2