max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.04491398001970236
        joint_name: shoulder_pan_joint
      - position: -1.276639509483432
        joint_name: shoulder_lift_joint
      - position: 1.773021686321382
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -0.4746952181564439
      - joint_name: wrist_2_joint
        position: 0.3567968562361561
      - position: 3.128915162364852
        joint_name: wrist_3_joint
allowed_planning_time: 60
num_planning_attempts: 2
group_name: manipulator
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]