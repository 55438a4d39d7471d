goal_constraints:
  - joint_constraints:
      - position: -1.469454480535742
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.05952310579635
      - position: 0.9801263941161145
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.08191838914671253
      - position: 1.359256659545926
        joint_name: wrist_2_joint
      - position: -3.139684480803294
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  joint_state:
    position: [-1.451518850947502, -0.3962670957719449, 1.687028968929078, 1.848605104649007, -1.374404949038129, -0.001091503508181012, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
group_name: manipulator
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2