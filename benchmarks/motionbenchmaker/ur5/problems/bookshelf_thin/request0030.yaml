workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.8958418501625408
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.7642738755028731
      - position: 1.327722702720776
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -0.565580054480092
      - joint_name: wrist_2_joint
        position: 2.033705021008693
      - position: 3.140535969317477
        joint_name: wrist_3_joint
allowed_planning_time: 60
group_name: manipulator
max_acceleration_scaling_factor: 0
num_planning_attempts: 2