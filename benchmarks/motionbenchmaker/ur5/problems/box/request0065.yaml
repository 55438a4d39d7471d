workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.115676058712449
        joint_name: shoulder_pan_joint
      - position: -0.2223498110334455
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.5893710558777657
      - position: -1.936065914556645
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.564004744946364
      - joint_name: wrist_3_joint
        position: 0.1974244557333773
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
allowed_planning_time: 60
group_name: manipulator
max_acceleration_scaling_factor: 0