planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_velocity_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: -0.3662565407422487
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.1035126369913266
      - joint_name: elbow_joint
        position: 1.196920879132592
      - position: -1.304105403184546
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.960730007188911
      - joint_name: wrist_3_joint
        position: -3.135991336442119
allowed_planning_time: 60