max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -0.7932350454524481
        joint_name: shoulder_pan_joint
      - position: -1.565117930844323
        joint_name: shoulder_lift_joint
      - position: 1.229850607705921
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.351663265881535
      - position: 0.5848114405222
        joint_name: wrist_2_joint
      - position: 3.131530411807828
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
group_name: manipulator