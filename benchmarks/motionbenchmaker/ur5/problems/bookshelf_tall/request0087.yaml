max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.158223933799018
      - position: -1.192157282624221
        joint_name: shoulder_lift_joint
      - position: -2.101355750377024
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.151880729639171
      - joint_name: wrist_2_joint
        position: 0.7782933999999557
      - position: 0.005921696729894485
        joint_name: wrist_3_joint
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: manipulator