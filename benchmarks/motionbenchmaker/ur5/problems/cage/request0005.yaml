workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.1978106578602755
      - joint_name: shoulder_lift_joint
        position: -0.3006593814977916
      - position: 1.008342216708976
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.271110409554828
      - position: -1.580650342318435
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.04250241112361949
max_acceleration_scaling_factor: 0
group_name: manipulator
num_planning_attempts: 2