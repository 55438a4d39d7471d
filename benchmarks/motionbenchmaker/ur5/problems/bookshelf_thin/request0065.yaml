max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.874819640894995
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.228323593822017
      - position: -1.437471859058813
        joint_name: elbow_joint
      - position: 0.5339004596803809
        joint_name: wrist_1_joint
      - position: 1.915922191045588
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.005119216306699774
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0