planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 1.0619734060384
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.7758844318143738
      - joint_name: elbow_joint
        position: 2.033305762152227
      - position: -1.262218520987192
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.87842628200158
      - position: -3.137746181338174
        joint_name: wrist_3_joint
num_planning_attempts: 2
group_name: manipulator
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]