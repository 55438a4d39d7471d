planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 2.740489582972458
        joint_name: shoulder_pan_joint
      - position: -1.03644962398486
        joint_name: shoulder_lift_joint
      - position: -1.759955069391766
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -0.3490612296051216
      - position: 1.460915049382644
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.005084999486001571
max_acceleration_scaling_factor: 0
group_name: manipulator
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2