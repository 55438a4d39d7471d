group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: -0.2455914149536704
        joint_name: shoulder_pan_joint
      - position: -0.5019040088383807
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.181827974936755
      - joint_name: wrist_1_joint
        position: -2.243655420986789
      - position: -1.569642262435945
        joint_name: wrist_2_joint
      - position: -0.007901056625341523
        joint_name: wrist_3_joint
num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60