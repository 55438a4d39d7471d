max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: 0.1922349273968495
        joint_name: shoulder_pan_joint
      - position: -0.4823425138865699
        joint_name: shoulder_lift_joint
      - position: 1.356059454205554
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 2.27504732915736
      - joint_name: wrist_2_joint
        position: -1.889855032657841
      - position: 0.01130172692978711
        joint_name: wrist_3_joint
group_name: manipulator
planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]