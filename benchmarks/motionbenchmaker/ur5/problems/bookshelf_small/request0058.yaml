start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.6460711806616555
        joint_name: shoulder_pan_joint
      - position: -0.6168163254993675
        joint_name: shoulder_lift_joint
      - position: -1.364751688081651
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 1.990056803902483
      - joint_name: wrist_2_joint
        position: 0.8183304460374627
      - joint_name: wrist_3_joint
        position: 3.130054552010257
group_name: manipulator
allowed_planning_time: 60
num_planning_attempts: 2