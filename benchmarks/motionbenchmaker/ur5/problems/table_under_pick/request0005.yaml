workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: 2.825596063197692
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.987816819430541
      - position: -1.028387395932788
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 3.014230807139783
      - joint_name: wrist_2_joint
        position: -1.36896199394637
      - position: -3.14124899331653
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: manipulator
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [-0.7274847953266012, -1.010031909165701, 2.098144304282945, -1.087641168824944, 1.359266435568187, -3.138937207781376, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2