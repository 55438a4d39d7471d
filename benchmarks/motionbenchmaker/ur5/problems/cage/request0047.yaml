num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.4867943021550588
      - position: -0.3245650356397207
        joint_name: shoulder_lift_joint
      - position: 0.9427176795127789
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.18501161956494
      - position: -1.567797128048058
        joint_name: wrist_2_joint
      - position: -0.03079083111855732
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0