num_planning_attempts: 2
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    position: [-1.802537460046861, -0.8722262018255785, 1.931293111440813, -1.055865420161727, 1.164882786721437, -3.14005538782036, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.674014739081041
        joint_name: shoulder_pan_joint
      - position: -1.12190153027953
        joint_name: shoulder_lift_joint
      - position: 1.057913718038087
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.06172373630847465
      - position: 1.295355054938792
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.141475612033216
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0