planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.349422419823904
      - joint_name: shoulder_lift_joint
        position: -2.439043286673811
      - joint_name: elbow_joint
        position: 0.8212888076264844
      - joint_name: wrist_1_joint
        position: 1.609880568215845
      - position: -1.906797701931214
        joint_name: wrist_2_joint
      - position: 3.139860988095175
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
group_name: manipulator
max_acceleration_scaling_factor: 0