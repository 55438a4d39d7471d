max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.8052027801079764
      - position: -1.222654668975298
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.193863902173978
      - position: 0.02902558754608741
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.20118169923214
      - position: 3.138592050337159
        joint_name: wrist_3_joint
group_name: manipulator
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-0.9419212728175343, -0.9114424137454562, 2.014836416546779, -1.104034747882763, 1.065770167528676, 3.140828621951797, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60