max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: manipulator
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.260123301341883
      - position: -0.05776396318060904
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.3906633193903989
      - joint_name: wrist_1_joint
        position: -1.913359346825867
      - position: -1.560581482046804
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.02895217364532045
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood