start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.2008753913722627
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.8172275112242543
      - joint_name: elbow_joint
        position: 2.350385068200003
      - joint_name: wrist_1_joint
        position: -1.539536899122597
      - position: 1.845813231169498
        joint_name: wrist_2_joint
      - position: 3.140910325455989
        joint_name: wrist_3_joint
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: manipulator