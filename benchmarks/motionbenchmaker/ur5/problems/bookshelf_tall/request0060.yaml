allowed_planning_time: 60
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.1391463263918867
      - position: -1.942274749268922
        joint_name: shoulder_lift_joint
      - position: 2.100132442878536
        joint_name: elbow_joint
      - position: 2.989295424033851
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -0.9321822085254058
      - joint_name: wrist_3_joint
        position: 0.00504932010472799
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""