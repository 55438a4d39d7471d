allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.0476794138975269
      - position: -1.788281237479897
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 2.295542993766548
      - position: -0.4961227386695029
        joint_name: wrist_1_joint
      - position: 0.5432075624690351
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.138841956222221
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: manipulator
max_acceleration_scaling_factor: 0