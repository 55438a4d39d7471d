allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: manipulator
num_planning_attempts: 2
start_state:
  joint_state:
    position: [-2.884442560063447, -2.287401847427232, -2.126219640958724, -1.869419895400942, -1.129968027033747, 3.140384087309368, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -3.046360058814655
      - position: -1.728921981261761
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.538680627385978
      - position: -3.012604000257954
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.291659154651674
      - position: 3.139638380257842
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0