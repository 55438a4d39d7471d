max_acceleration_scaling_factor: 0
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.08419371455017077
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.6002265097409257
      - joint_name: elbow_joint
        position: 1.364070956335737
      - joint_name: wrist_1_joint
        position: -2.325293928876031
      - joint_name: wrist_2_joint
        position: -1.577848332107759
      - position: -0.004235011397299725
        joint_name: wrist_3_joint
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: manipulator