start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
group_name: manipulator
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.585783017180894
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.907504747506657
      - joint_name: elbow_joint
        position: -2.179278721361826
      - joint_name: wrist_1_joint
        position: 1.95349809892848
      - position: 1.290214071163224
        joint_name: wrist_2_joint
      - position: 0.002271235309033137
        joint_name: wrist_3_joint
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]