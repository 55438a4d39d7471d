planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: manipulator
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: -0.4642136880970077
        joint_name: shoulder_pan_joint
      - position: 0.0649331033632794
        joint_name: shoulder_lift_joint
      - position: 1.363739740695182
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.437642332328615
      - position: 1.808597628135527
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.137593033392626
max_acceleration_scaling_factor: 0
num_planning_attempts: 2