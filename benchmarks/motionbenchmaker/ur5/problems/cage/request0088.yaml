max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.3461872551322059
      - joint_name: shoulder_lift_joint
        position: -0.573811179785932
      - joint_name: elbow_joint
        position: 1.246370135309844
      - position: -2.251197950802755
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.577747660986003
      - position: 0.03406734933190542
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
group_name: manipulator
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""