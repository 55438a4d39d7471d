workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.6699879273963074
        joint_name: shoulder_pan_joint
      - position: -1.392070616513481
        joint_name: shoulder_lift_joint
      - position: 0.290152384982233
        joint_name: elbow_joint
      - position: 1.110041624423809
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 2.020631604448312
      - position: 3.136870679344654
        joint_name: wrist_3_joint
num_planning_attempts: 2
group_name: manipulator
max_velocity_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]