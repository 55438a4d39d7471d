planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: manipulator
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: 0.1693885643534546
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.283756168998085
      - position: 1.022017306792056
        joint_name: elbow_joint
      - position: -2.308854221861121
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.5793855953685
      - joint_name: wrist_3_joint
        position: -0.1612427148614068