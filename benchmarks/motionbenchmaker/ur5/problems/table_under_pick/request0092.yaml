workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-0.5814744728278298, -1.033393881578318, 1.975564435168195, -0.9398890535545127, 1.368529991555636, 3.138720356208427, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: -0.5674161291438629
        joint_name: shoulder_pan_joint
      - position: -1.14680562566241
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.9270672595109464
      - joint_name: wrist_1_joint
        position: 0.2220406769156755
      - joint_name: wrist_2_joint
        position: 1.382058741212001
      - position: 3.141300676610844
        joint_name: wrist_3_joint