allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
group_name: manipulator
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.659047598577704
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.2413434363444146
      - position: 2.160348326316055
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 1.20086354864472
      - joint_name: wrist_2_joint
        position: -0.4258886940122993
      - joint_name: wrist_3_joint
        position: 0.01552246773829955