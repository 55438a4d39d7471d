allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 2.921839363534357
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.818289064922265
      - joint_name: elbow_joint
        position: -0.9264010050315979
      - joint_name: wrist_1_joint
        position: -0.966369277037244
      - position: 1.579747501550508
        joint_name: wrist_2_joint
      - position: 0.1027135702587858
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: manipulator
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]