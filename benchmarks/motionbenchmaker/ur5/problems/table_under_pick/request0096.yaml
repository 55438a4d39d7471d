num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 1.841210734497281
      - position: -2.058205570009662
        joint_name: shoulder_lift_joint
      - position: -1.028259281256408
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 3.084127984497333
      - joint_name: wrist_2_joint
        position: -1.488518740156936
      - position: 3.138878013973281
        joint_name: wrist_3_joint
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-1.792817859928326, -0.8382629479500829, 1.906901200155039, -1.065531436781137, 1.159245022870378, 3.138510623132398, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: manipulator
max_velocity_scaling_factor: 0