num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
group_name: manipulator
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.09902534481997124
      - joint_name: shoulder_lift_joint
        position: -0.5898308434544817
      - joint_name: elbow_joint
        position: 1.278197169307929
      - joint_name: wrist_1_joint
        position: -2.249399536600598
      - joint_name: wrist_2_joint
        position: -1.566218077281395
      - position: -0.134133717209995
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]