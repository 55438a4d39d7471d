allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.115045220608859
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.020728988538986
      - joint_name: elbow_joint
        position: 2.014293796324425
      - position: 0.0098080902915076
        joint_name: wrist_1_joint
      - position: 1.705699886719592
        joint_name: wrist_2_joint
      - position: -3.141250961960293
        joint_name: wrist_3_joint
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: manipulator
max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]