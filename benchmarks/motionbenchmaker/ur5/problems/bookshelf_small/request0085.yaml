max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.568842068245785
      - joint_name: shoulder_lift_joint
        position: -1.790412508591035
      - position: -1.752942289589551
        joint_name: elbow_joint
      - position: -2.731054302940077
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -2.343045435006327
      - joint_name: wrist_3_joint
        position: -3.127298530487637
group_name: manipulator
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0