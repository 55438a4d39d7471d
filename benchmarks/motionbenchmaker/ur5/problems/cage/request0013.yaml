allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 0.008431943248276818
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.365389543883038
      - joint_name: elbow_joint
        position: 1.039871651185
      - position: -2.252660629803715
        joint_name: wrist_1_joint
      - position: -1.563272055535669
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.1712590682569673
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
group_name: manipulator
max_velocity_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""