num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.06512775616982583
        joint_name: shoulder_pan_joint
      - position: -0.2813181208634598
        joint_name: shoulder_lift_joint
      - position: 2.077573782487552
        joint_name: elbow_joint
      - position: 1.339568039187079
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.543128665823364
      - joint_name: wrist_3_joint
        position: -0.00453655678857838
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: manipulator
max_velocity_scaling_factor: 0