workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.5189408809289832
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.5996459720688864
      - joint_name: elbow_joint
        position: 1.345053949133221
      - joint_name: wrist_1_joint
        position: -2.313007772571385
      - position: -1.571543556264207
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.1753046941369449
group_name: manipulator
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]