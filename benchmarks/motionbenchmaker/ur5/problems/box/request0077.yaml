max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: 0.3480184230141706
        joint_name: shoulder_pan_joint
      - position: -0.5120322220690321
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.159439843811694
      - position: -2.228720337054622
        joint_name: wrist_1_joint
      - position: -1.568977608234581
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.1106152325221315
planner_id: BKPIECEGood