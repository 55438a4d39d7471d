planner_id: BKPIECEGood
group_name: manipulator
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.687165805928102
      - position: -1.467115994461569
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.102143235507703
      - position: 2.546681208332069
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -0.2047579566792365
      - joint_name: wrist_3_joint
        position: -3.116563687036634
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]