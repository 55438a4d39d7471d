start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.9095773347323901
      - joint_name: shoulder_lift_joint
        position: -0.3826809120071557
      - joint_name: elbow_joint
        position: 0.6877415397703452
      - joint_name: wrist_1_joint
        position: -1.88089764615589
      - joint_name: wrist_2_joint
        position: -1.571209434447603
      - position: -0.1854647588693329
        joint_name: wrist_3_joint
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: manipulator
allowed_planning_time: 60