allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: manipulator
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.09441229687663819
      - joint_name: shoulder_lift_joint
        position: -0.5282535176141389
      - joint_name: elbow_joint
        position: 1.245862667970647
      - position: -2.280899782302841
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.574210684995366
      - joint_name: wrist_3_joint
        position: -0.0526666077905385
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0