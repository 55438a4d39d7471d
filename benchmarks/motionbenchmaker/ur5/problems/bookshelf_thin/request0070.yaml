max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.193923741411395
      - joint_name: shoulder_lift_joint
        position: -0.5001226740192301
      - position: 1.796318514377126
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.303717911768394
      - joint_name: wrist_2_joint
        position: 0.8534930051693889
      - position: -3.138710836701625
        joint_name: wrist_3_joint
group_name: manipulator