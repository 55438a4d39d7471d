max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-0.7821276346166877, -0.9465394388549233, 2.14340519812227, -1.198099070647786, 1.32926521941787, -3.138569944476105, 0, 0, 0, 0, 0, 0]
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.7882085507802767
      - position: -1.330530056488143
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.351318915447023
      - position: -0.02290102827895672
        joint_name: wrist_1_joint
      - position: 1.322913321549775
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.141029052400579
group_name: manipulator