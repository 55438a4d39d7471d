goal_constraints:
  - joint_constraints:
      - position: 1.078044103367963
        joint_name: shoulder_pan_joint
      - position: -0.5326764512896464
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.8870344765011124
      - position: -1.928235220603611
        joint_name: wrist_1_joint
      - position: -1.561807646560506
        joint_name: wrist_2_joint
      - position: -0.3701910856667354
        joint_name: wrist_3_joint
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0