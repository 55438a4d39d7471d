group_name: manipulator
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: -2.490264879394198
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.976303710377454
      - position: -2.331326635934311
        joint_name: elbow_joint
      - position: 1.17527057986751
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 2.142786267242729
      - position: -0.0002406823025064431
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0