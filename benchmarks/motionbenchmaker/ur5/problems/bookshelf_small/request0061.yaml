planner_id: BKPIECEGood
group_name: manipulator
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.435185165749103
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.557613505641358
      - position: -1.286309669311957
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -0.2941706518690363
      - position: 2.393336647138583
        joint_name: wrist_2_joint
      - position: -0.002643243680698232
        joint_name: wrist_3_joint
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2