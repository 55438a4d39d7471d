planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: manipulator
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.5561289118885683
      - joint_name: shoulder_lift_joint
        position: -0.7053484485589323
      - joint_name: elbow_joint
        position: 1.236479409419242
      - joint_name: wrist_1_joint
        position: -2.093612260621547
      - joint_name: wrist_2_joint
        position: -1.56349100122506
      - position: -0.2315942641206624
        joint_name: wrist_3_joint