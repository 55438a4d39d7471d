planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.284184542192717
      - joint_name: shoulder_lift_joint
        position: -1.187284894929678
      - joint_name: elbow_joint
        position: 2.281540847254352
      - position: 2.067608916474061
        joint_name: wrist_1_joint
      - position: -0.4713715877633708
        joint_name: wrist_2_joint
      - position: -0.02573464860658356
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
allowed_planning_time: 60