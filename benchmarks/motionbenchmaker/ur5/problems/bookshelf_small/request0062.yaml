max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: manipulator
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: 1.252147788360141
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.2524730012056675
      - position: -1.535684062764278
        joint_name: elbow_joint
      - position: 1.778297939307678
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.787083589064758
      - position: 3.129465847315025
        joint_name: wrist_3_joint
allowed_planning_time: 60
num_planning_attempts: 2