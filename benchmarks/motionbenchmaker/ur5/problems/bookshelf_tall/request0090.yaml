start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.8079939225399309
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.8053578933223078
      - joint_name: elbow_joint
        position: 1.593547883594876
      - joint_name: wrist_1_joint
        position: 2.377821922866158
      - position: -0.3452264452131402
        joint_name: wrist_2_joint
      - position: -0.01659556287077258
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""