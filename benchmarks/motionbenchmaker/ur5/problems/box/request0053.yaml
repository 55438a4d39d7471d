allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.3592790786270548
      - position: -0.6439395141461828
        joint_name: shoulder_lift_joint
      - position: 1.350283257047599
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.28666278672829
      - joint_name: wrist_2_joint
        position: -1.568155703119966
      - joint_name: wrist_3_joint
        position: -0.1870996781403606
group_name: manipulator