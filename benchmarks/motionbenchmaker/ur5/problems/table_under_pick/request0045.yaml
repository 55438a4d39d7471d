workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
group_name: manipulator
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 2.510382466808701
      - joint_name: shoulder_lift_joint
        position: -2.111760059693719
      - joint_name: elbow_joint
        position: -0.9397769529909998
      - position: 3.051331071431009
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.379593829784014
      - position: -3.141446130856749
        joint_name: wrist_3_joint
start_state:
  joint_state:
    position: [2.490708745947098, -2.773231794815689, -1.58240635101551, 1.212083068571189, 1.404104556837926, -0.001875051760673567, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]