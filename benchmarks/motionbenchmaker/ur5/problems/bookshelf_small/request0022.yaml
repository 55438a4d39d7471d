allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: manipulator
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: 1.766671491516853
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.8474539616148175
      - joint_name: elbow_joint
        position: 2.218096108445331
      - position: 1.772603406712124
        joint_name: wrist_1_joint
      - position: -2.40523275734816
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.0001975657077464614