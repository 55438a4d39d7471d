start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.2788337942884012
        joint_name: shoulder_pan_joint
      - position: -1.036000387236051
        joint_name: shoulder_lift_joint
      - position: 1.840584796871257
        joint_name: elbow_joint
      - position: -0.8077408871176998
        joint_name: wrist_1_joint
      - position: 1.663707386684622
        joint_name: wrist_2_joint
      - position: 3.138812015766963
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: manipulator
allowed_planning_time: 60
max_acceleration_scaling_factor: 0