group_name: manipulator
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.65067281103051
      - position: -2.056452460141486
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.039523622354467
      - position: 3.09806137680332
        joint_name: wrist_1_joint
      - position: -1.300971283512987
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.141442531925751
start_state:
  joint_state:
    position: [-1.596775801812982, -2.784361567815719, -1.582017101486773, 1.224441957945773, 1.246976493606849, 0.0008525870901630055, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0