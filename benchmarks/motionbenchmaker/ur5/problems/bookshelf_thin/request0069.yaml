planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.8890910106178976
      - joint_name: shoulder_lift_joint
        position: -0.0882306840278021
      - position: 1.67953564162774
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 1.558491484410203
      - position: -1.114310600324899
        joint_name: wrist_2_joint
      - position: -0.008750142676685989
        joint_name: wrist_3_joint
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0