max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: manipulator
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.6470268979099694
      - joint_name: shoulder_lift_joint
        position: -1.088813503195088
      - joint_name: elbow_joint
        position: 0.8977617380579836
      - position: 0.1934724162303867
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.522681053497595
      - position: 3.138655787013972
        joint_name: wrist_3_joint
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0.5751509732907092, -0.8981480637442083, 1.795009225367733, -0.8966860727116823, 1.450573930157961, 3.138702805703422, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2