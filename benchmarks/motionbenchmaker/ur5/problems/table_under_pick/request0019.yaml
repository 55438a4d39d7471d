goal_constraints:
  - joint_constraints:
      - position: 2.372412266508032
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.386745522288636
      - position: -0.7348606342468702
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 3.118666886400662
      - joint_name: wrist_2_joint
        position: -1.412799832344664
      - position: -3.139391114824508
        joint_name: wrist_3_joint
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-1.085128403275783, -0.5240179264390334, 1.566003634018535, -1.039823123371322, 1.410194011075876, 3.141259316593635, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: manipulator