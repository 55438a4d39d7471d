planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -2.508325038267868
        joint_name: shoulder_pan_joint
      - position: -2.258997133404079
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.377272564674872
      - position: 0.4850791080866968
        joint_name: wrist_1_joint
      - position: 1.932347873074659
        joint_name: wrist_2_joint
      - position: 0.004172479158342624
        joint_name: wrist_3_joint
group_name: manipulator
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]