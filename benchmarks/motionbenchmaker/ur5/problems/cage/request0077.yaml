max_acceleration_scaling_factor: 0
group_name: manipulator
planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: -0.2938086721942388
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.6194399248892615
      - joint_name: elbow_joint
        position: 1.402298587759224
      - joint_name: wrist_1_joint
        position: -2.347282432207386
      - joint_name: wrist_2_joint
        position: -1.56933120961133
      - joint_name: wrist_3_joint
        position: -0.1867800369230051
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]