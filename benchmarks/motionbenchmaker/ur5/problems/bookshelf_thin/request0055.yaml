goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.15505667287809
      - position: 0.08070216838732762
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.354376559775776
      - position: -1.441297844790802
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.73164187545138
      - position: 3.134008270812791
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2