allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 0.465822433333881
        joint_name: shoulder_pan_joint
      - position: 0.06798054388962475
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -0.2597112123814101
      - position: -1.379281050575758
        joint_name: wrist_1_joint
      - position: -1.578722849578895
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.09248820973012405
group_name: manipulator
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0