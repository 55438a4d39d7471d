max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.2210260849406036
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.4591846897851802
      - joint_name: elbow_joint
        position: 1.037325269832103
      - position: -2.144928054257525
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.56661199927591
      - position: 0.014459490644586
        joint_name: wrist_3_joint
allowed_planning_time: 60
group_name: manipulator
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]