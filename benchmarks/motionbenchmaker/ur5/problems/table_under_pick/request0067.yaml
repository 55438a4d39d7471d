planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-0.7413568347563809, -1.019535196706885, 2.148284531994786, -1.127778621821644, 1.166998406828633, 3.139375896783506, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: -0.646229647408792
        joint_name: shoulder_pan_joint
      - position: -1.445289114990313
        joint_name: shoulder_lift_joint
      - position: 1.418179352028445
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.02599366650259624
      - joint_name: wrist_2_joint
        position: 1.264049677332522
      - position: -3.140681049552404
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
num_planning_attempts: 2
group_name: manipulator