goal_constraints:
  - joint_constraints:
      - position: 2.41162890287427
        joint_name: shoulder_pan_joint
      - position: -2.056010748010463
        joint_name: shoulder_lift_joint
      - position: -0.9947355526067962
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 3.052925237482357
      - joint_name: wrist_2_joint
        position: -1.42636479156646
      - joint_name: wrist_3_joint
        position: 3.139531519601533
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: manipulator
start_state:
  joint_state:
    position: [-1.074418813585595, -0.8892407280101721, 1.956375626163786, -1.069317787386171, 1.368269334841133, -3.138936979629439, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
allowed_planning_time: 60