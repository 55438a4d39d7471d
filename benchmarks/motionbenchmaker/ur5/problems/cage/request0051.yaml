max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.07490845411005023
        joint_name: shoulder_pan_joint
      - position: -0.3698492875469258
        joint_name: shoulder_lift_joint
      - position: 0.9187701627216027
        joint_name: elbow_joint
      - position: -2.110060973271805
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.568906502251022
      - position: -0.1387422049019913
        joint_name: wrist_3_joint
allowed_planning_time: 60
group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]