max_velocity_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -1.811916325142876
        joint_name: shoulder_pan_joint
      - position: -0.1121994755278992
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.689630609990613
      - joint_name: wrist_1_joint
        position: -1.354043209071041
      - joint_name: wrist_2_joint
        position: -0.5871367020243962
      - position: 0.008310508178517455
        joint_name: wrist_3_joint
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0