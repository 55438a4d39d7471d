allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: -1.497458977037365
        joint_name: shoulder_pan_joint
      - position: -1.378830337209795
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.112601338225448
      - position: 0.2737502272279363
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 0.3813104132629227
      - joint_name: wrist_3_joint
        position: 3.13420757297239
group_name: manipulator
num_planning_attempts: 2
max_velocity_scaling_factor: 0