allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: manipulator
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.05544267492095527
      - position: -0.4554358682479859
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.002482702614103
      - position: -2.122421221848688
        joint_name: wrist_1_joint
      - position: -1.565917415486032
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.1889885004743096
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]