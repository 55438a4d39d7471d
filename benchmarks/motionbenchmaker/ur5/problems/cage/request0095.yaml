allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.4621202235543246
      - joint_name: shoulder_lift_joint
        position: -0.3781857279340999
      - joint_name: elbow_joint
        position: 1.114392842253609
      - position: -2.307864625170135
        joint_name: wrist_1_joint
      - position: -1.566675067253175
        joint_name: wrist_2_joint
      - position: 0.01557683863080245
        joint_name: wrist_3_joint
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: manipulator