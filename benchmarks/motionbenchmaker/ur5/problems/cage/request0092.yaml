start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.2039005565967694
      - joint_name: shoulder_lift_joint
        position: -0.2107579609708869
      - joint_name: elbow_joint
        position: 0.7962301425624091
      - position: -2.163179832882346
        joint_name: wrist_1_joint
      - position: -1.560522615370121
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.1726893909840766
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: manipulator
num_planning_attempts: 2
max_acceleration_scaling_factor: 0