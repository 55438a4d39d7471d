start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: -0.310579499122918
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.685120233352378
      - joint_name: elbow_joint
        position: 2.235585055379816
      - joint_name: wrist_1_joint
        position: -0.5403092885346255
      - position: 1.77347511056747
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.132629382283711
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0