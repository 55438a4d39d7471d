planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.5793481884702982
      - position: -0.91826405610297
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.631448679138322
      - joint_name: wrist_1_joint
        position: -0.7074228442883735
      - joint_name: wrist_2_joint
        position: 1.630086675683512
      - position: 3.133870602823067
        joint_name: wrist_3_joint
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0