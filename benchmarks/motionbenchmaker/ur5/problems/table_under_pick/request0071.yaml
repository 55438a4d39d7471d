max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
group_name: manipulator
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.6708434821840111
        joint_name: shoulder_pan_joint
      - position: -1.259644014008399
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.306323017689334
      - joint_name: wrist_1_joint
        position: -0.04689739121777063
      - joint_name: wrist_2_joint
        position: 1.198355884472583
      - joint_name: wrist_3_joint
        position: -3.139225903555429
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [2.967774609148588, -2.272607650693662, -2.052265975143956, -1.960537708131345, -1.449964545424115, 3.141561290971413, 0, 0, 0, 0, 0, 0]
allowed_planning_time: 60
max_velocity_scaling_factor: 0