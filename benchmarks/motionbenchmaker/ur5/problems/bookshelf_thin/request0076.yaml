planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.294523006396379
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.05844369144218655
      - joint_name: elbow_joint
        position: 0.9775250678395841
      - position: 2.100975066430742
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -0.8436185984605757
      - joint_name: wrist_3_joint
        position: -0.00438252741928634
num_planning_attempts: 2