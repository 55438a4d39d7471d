planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.248967137993948
        joint_name: shoulder_pan_joint
      - position: -1.236104513291258
        joint_name: shoulder_lift_joint
      - position: 1.359435001947878
        joint_name: elbow_joint
      - position: -0.1224966293363953
        joint_name: wrist_1_joint
      - position: 1.6330253481611
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.14158008538405
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-1.509235874317441, -2.381895058400203, -1.95328057014639, -1.947164628478073, -1.125766094109682, -3.139882985866807, 0, 0, 0, 0, 0, 0]