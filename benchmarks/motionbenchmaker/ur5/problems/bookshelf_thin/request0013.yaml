allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.9207515622038065
      - position: -0.1978387522460138
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -0.69856444750999
      - joint_name: wrist_1_joint
        position: -2.254111356092632
      - position: -2.120016461750592
        joint_name: wrist_2_joint
      - position: -0.00474046799895874
        joint_name: wrist_3_joint
planner_id: BKPIECEGood