max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: -0.03069365573678729
        joint_name: shoulder_pan_joint
      - position: -0.4707864278142367
        joint_name: shoulder_lift_joint
      - position: 1.324854250925272
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 2.292866316839057
      - position: -1.730922398161349
        joint_name: wrist_2_joint
      - position: -0.006246226957924225
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
group_name: manipulator
num_planning_attempts: 2