planner_id: BKPIECEGood
group_name: manipulator
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.1347071269377672
      - joint_name: shoulder_lift_joint
        position: -0.6603834954526627
      - joint_name: elbow_joint
        position: 1.548274979677585
      - position: -2.451384926193164
        joint_name: wrist_1_joint
      - position: -1.565281597571018
        joint_name: wrist_2_joint
      - position: -0.07763331036027621
        joint_name: wrist_3_joint
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]