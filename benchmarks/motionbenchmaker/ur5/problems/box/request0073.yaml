max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.002766429548540793
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.5333811691533709
      - position: 1.13637932745802
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.171761347590227
      - joint_name: wrist_2_joint
        position: -1.571894395569924
      - position: 0.1176853932588887
        joint_name: wrist_3_joint
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
group_name: manipulator
num_planning_attempts: 2