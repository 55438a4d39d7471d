num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-1.430513419287531, -2.830861368206126, -1.602921510387882, 1.293067369471572, 1.419295664498343, 0.001351481660562582, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 1.334486211434014
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.937252292548815
      - position: 0.8738030952745122
        joint_name: elbow_joint
      - position: 0.0658491712531737
        joint_name: wrist_1_joint
      - position: 1.345460731205423
        joint_name: wrist_2_joint
      - position: 3.141090037492188
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0