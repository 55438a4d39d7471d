num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -0.2478763985878732
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.109787882843133
      - joint_name: elbow_joint
        position: 0.9996385150069781
      - joint_name: wrist_1_joint
        position: 0.1095506211995424
      - position: 1.141357678268979
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.138903514752617
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [-2.950612277754288, -2.684559410527717, -1.757292756816542, 1.300303787083281, 1.56138058142587, -0.001190379209780476, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
group_name: manipulator
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0