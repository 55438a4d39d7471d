planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [-2.466603720345957, -2.221883489694211, -2.187264227597764, -1.872422553253448, -1.195329207169368, 3.140824363429443, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.456831236747737
        joint_name: shoulder_pan_joint
      - position: -1.714950593321965
        joint_name: shoulder_lift_joint
      - position: -1.508470154630076
        joint_name: elbow_joint
      - position: -3.056530890849562
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.187625485610412
      - position: 3.139236922442802
        joint_name: wrist_3_joint