goal_constraints:
  - joint_constraints:
      - position: 2.059883823559931
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.907128601181598
      - position: -1.035884199844418
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 2.941485871546087
      - position: -1.309729389967854
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.139791323376761
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
group_name: manipulator
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [2.145078781990942, -2.133540072626137, -1.902264598165467, -2.249367036171653, -1.22403325854286, -3.138869335026733, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood