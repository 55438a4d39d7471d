planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.480062353138987
      - joint_name: shoulder_lift_joint
        position: -0.948549054525674
      - joint_name: elbow_joint
        position: 0.6528181500886356
      - joint_name: wrist_1_joint
        position: 0.2975896278114384
      - joint_name: wrist_2_joint
        position: 1.411515980579249
      - joint_name: wrist_3_joint
        position: 3.140540318288386
start_state:
  joint_state:
    position: [-1.48269621751972, -0.5369887823929907, 1.784788187962422, 1.896358105405545, -1.40806737868268, -0.002812928332731581, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60