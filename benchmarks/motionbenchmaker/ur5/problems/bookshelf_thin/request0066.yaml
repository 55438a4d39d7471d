start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: manipulator
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.373224163582335
        joint_name: shoulder_pan_joint
      - position: -1.017622202494159
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.091073568426966
      - joint_name: wrist_1_joint
        position: -0.07152132076893199
      - position: 0.8929741162875282
        joint_name: wrist_2_joint
      - position: -3.134685783418231
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
allowed_planning_time: 60