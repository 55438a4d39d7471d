goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.03624165894832693
      - joint_name: shoulder_lift_joint
        position: -0.7106673373212666
      - position: 1.2220850553091
        joint_name: elbow_joint
      - position: -0.5076429954893672
        joint_name: wrist_1_joint
      - position: 1.998094992011259
        joint_name: wrist_2_joint
      - position: 3.140703890162113
        joint_name: wrist_3_joint
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: manipulator