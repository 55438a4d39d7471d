allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
group_name: manipulator
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.806392807312744
      - joint_name: shoulder_lift_joint
        position: -2.90079053349711
      - position: -0.8110594213231048
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.000991841247976
      - position: 1.567731756816382
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.04473948330105997