planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
group_name: manipulator
max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.6882868344803825
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.6048243083068456
      - joint_name: elbow_joint
        position: 1.689533984125517
      - position: 2.054880030688235
        joint_name: wrist_1_joint
      - position: -1.759300489625006
        joint_name: wrist_2_joint
      - position: -0.008656764862451573
        joint_name: wrist_3_joint
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2