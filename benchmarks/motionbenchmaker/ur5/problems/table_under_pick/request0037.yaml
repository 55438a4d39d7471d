workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.844682001708723, -2.639805326636217, -1.631203285807971, 1.129505687574376, 1.521081424739017, -0.0007489145687601769, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: -1.57658632428158
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.8953603948819565
      - joint_name: elbow_joint
        position: 0.551239943468904
      - joint_name: wrist_1_joint
        position: 0.3429012374872644
      - position: 1.340171770815643
        joint_name: wrist_2_joint
      - position: 3.141546413232976
        joint_name: wrist_3_joint
num_planning_attempts: 2