max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
allowed_planning_time: 60
num_planning_attempts: 2
group_name: manipulator
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 0.08386598920455555
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.3916866952259963
      - position: 0.8053462323634101
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.992626642778833
      - position: -1.574807974052014
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.1228075907077564
max_velocity_scaling_factor: 0