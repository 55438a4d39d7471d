allowed_planning_time: 60
num_planning_attempts: 2
group_name: manipulator
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -1.401733115073708
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.6107414444823951
      - joint_name: elbow_joint
        position: 1.289599880864738
      - joint_name: wrist_1_joint
        position: -2.245131094474357
      - joint_name: wrist_2_joint
        position: -1.564426433046769
      - position: 0.05806118400073105
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood