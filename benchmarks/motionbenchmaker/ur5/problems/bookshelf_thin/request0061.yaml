max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.933283331923684
        joint_name: shoulder_pan_joint
      - position: -2.777634504734869
        joint_name: shoulder_lift_joint
      - position: -1.327108892412814
        joint_name: elbow_joint
      - position: -2.167179984725826
        joint_name: wrist_1_joint
      - position: -2.095005616090102
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.140775277089561
planner_id: BKPIECEGood
group_name: manipulator
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]