group_name: manipulator
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.8280666631678932
      - joint_name: shoulder_lift_joint
        position: -0.3427267569300384
      - position: 1.040664441266355
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.274103167662876
      - position: -1.563950456617539
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.3068329548668183
max_velocity_scaling_factor: 0