workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: manipulator
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.03957323181580052
      - joint_name: shoulder_lift_joint
        position: -0.5030478059989634
      - position: 1.735910663779396
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.242883847615672
      - position: 0.9509599834170912
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.129053810554406
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]