max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [-1.162517720765349, -0.8772847127182288, 1.717495030569024, -0.8384384134294346, 1.316359089122938, -3.139849161511329, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: 2.338298191748485
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.286347214204056
      - position: -0.4934987356630215
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 2.779468120975026
      - joint_name: wrist_2_joint
        position: -1.467989156459914
      - joint_name: wrist_3_joint
        position: -3.139918629579126
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
num_planning_attempts: 2