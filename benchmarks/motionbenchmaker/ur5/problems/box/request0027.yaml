start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.7470399915912082
      - position: -0.4077251799679264
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.149270236475623
      - joint_name: wrist_1_joint
        position: -2.302625781407849
      - joint_name: wrist_2_joint
        position: -1.566026030101236
      - joint_name: wrist_3_joint
        position: -0.09356515766229449
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0