group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -0.609573547140277
      - position: -0.6310424050764963
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.267838637343828
      - joint_name: wrist_1_joint
        position: -2.20999643730966
      - joint_name: wrist_2_joint
        position: -1.572833204637406
      - position: -0.2169776057202998
        joint_name: wrist_3_joint