allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.7987263680538792
      - position: -0.3345366458781083
        joint_name: shoulder_lift_joint
      - position: -1.722399695655146
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.078160633361649
      - joint_name: wrist_2_joint
        position: -1.689051653089938
      - position: 0.01062491051851545
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0