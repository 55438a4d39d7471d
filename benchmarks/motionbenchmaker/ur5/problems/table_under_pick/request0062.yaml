group_name: manipulator
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.08545972257934606
        joint_name: shoulder_pan_joint
      - position: -1.081050832931495
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.9838339037879471
      - position: 0.09755882419707157
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.497779958005066
      - joint_name: wrist_3_joint
        position: -3.13876661590021
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    position: [0.04794173226980565, -0.4369548517656368, 1.766106427432243, 1.814984128615286, -1.46425220538706, -0.001080363772316439, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]