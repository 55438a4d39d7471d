workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
group_name: manipulator
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.312039465378228
      - joint_name: shoulder_lift_joint
        position: -1.955160384971939
      - position: -1.125440682673084
        joint_name: elbow_joint
      - position: 3.081781075025496
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.368370547768802
      - position: -3.139424757509255
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0.3634157402688337, -0.9352414251590465, 2.03214290886913, -1.096481566273185, 1.306428407093486, -3.139657402545569, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]