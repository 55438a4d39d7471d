allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: manipulator
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.614997921008618
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.979751481195267
      - position: -1.291564421694422
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -3.011056705698384
      - joint_name: wrist_2_joint
        position: -1.52054329630394
      - position: -3.139507697161362
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.165705225429362, -0.7054419386294426, 1.874850619551682, -1.166394245038743, 1.260743260562247, 3.14152509729544, 0, 0, 0, 0, 0, 0]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0