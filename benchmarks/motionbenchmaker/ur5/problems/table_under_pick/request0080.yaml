planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 0.1902931598001855
        joint_name: shoulder_pan_joint
      - position: -1.06942116991049
        joint_name: shoulder_lift_joint
      - position: 1.274061476339742
        joint_name: elbow_joint
      - position: -0.2071356445760535
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.313652032976913
      - joint_name: wrist_3_joint
        position: -3.13997606480302
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0.1886796412967076, -0.5970641555725646, 1.835600185439831, -1.23849865019532, 1.310276171098558, 3.139864146198204, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
group_name: manipulator