max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.54393224763913
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.801015647641529
      - joint_name: elbow_joint
        position: 1.530539823063311
      - joint_name: wrist_1_joint
        position: 0.2642731266786358
      - position: 0.5510763387744223
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.135186383745307
max_acceleration_scaling_factor: 0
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
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60