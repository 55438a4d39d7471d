group_name: manipulator
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: -0.7711375567694443
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.2700812308607794
      - joint_name: elbow_joint
        position: 2.026722984911388
      - position: 1.385193458248783
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.286730454098572
      - joint_name: wrist_3_joint
        position: 0.001118649137127766
planner_id: BKPIECEGood
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""