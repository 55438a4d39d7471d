max_velocity_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.627148590725402
      - position: -2.737151313419298
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -0.9917538680424484
      - position: -0.9808101854277208
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.560861962801871
      - joint_name: wrist_3_joint
        position: 0.04832490368330106
group_name: manipulator