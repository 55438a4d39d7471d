planner_id: BKPIECEGood
group_name: manipulator
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 3.104271346774831
      - joint_name: shoulder_lift_joint
        position: -2.09766972960959
      - joint_name: elbow_joint
        position: -1.133542121254495
      - position: -3.05803416945298
        joint_name: wrist_1_joint
      - position: -1.922267645052334
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 3.134245110941251
num_planning_attempts: 2