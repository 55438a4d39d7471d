max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: manipulator
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.2229180664513174
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.3705892019603
      - joint_name: elbow_joint
        position: 1.455816233306378
      - joint_name: wrist_1_joint
        position: -0.08493817502073903
      - position: 1.125344421161097
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.140666189050323
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-0.2128493094820292, -0.9005565422101987, 2.1736391221941, -1.272316504619612, 1.137285668560691, 3.138563864691981, 0, 0, 0, 0, 0, 0]