num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0.6789445871768313, -0.9163868904589755, 1.950152070398921, -1.033144388348414, 1.334717995038288, -3.14127654523402, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.7732840340850732
      - joint_name: shoulder_lift_joint
        position: -1.056407066361476
      - position: 0.9156405154183223
        joint_name: elbow_joint
      - position: 0.1399821109678548
        joint_name: wrist_1_joint
      - position: 1.425852625840678
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.140477861180087
group_name: manipulator
max_acceleration_scaling_factor: 0