max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
group_name: manipulator
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.299720486961948
      - position: -0.3938261671980952
        joint_name: shoulder_lift_joint
      - position: 1.406420923742163
        joint_name: elbow_joint
      - position: -1.006786003358852
        joint_name: wrist_1_joint
      - position: 0.7702713216691323
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.136250261308284
max_acceleration_scaling_factor: 0