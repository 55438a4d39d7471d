start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0.0648443079070839, -0.3362810004359963, 1.594673224443198, 1.883924156253278, -1.348828187875023, -0.002911632858535061, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.1241043142106831
      - position: -0.8976293363599699
        joint_name: shoulder_lift_joint
      - position: 0.7722582366942256
        joint_name: elbow_joint
      - position: 0.1266439093335848
        joint_name: wrist_1_joint
      - position: 1.409998054549691
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.141251910405413
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: manipulator