group_name: manipulator
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 1.280878920105537
      - position: -0.3923452732870756
        joint_name: shoulder_lift_joint
      - position: 0.9487332574203122
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.135397129177024
      - joint_name: wrist_2_joint
        position: -1.573185297147739
      - position: 0.02052886713827268
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
planner_id: BKPIECEGood