max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-1.316651110582588, -1.09694041806764, 2.096867820109266, -0.9972335150680955, 1.531412839536958, 3.139493020145431, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.309805461352599
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.319119065674363
      - joint_name: elbow_joint
        position: 1.161528310051095
      - joint_name: wrist_1_joint
        position: 0.1604826913813626
      - joint_name: wrist_2_joint
        position: 1.537111230487179
      - position: 3.139359856699672
        joint_name: wrist_3_joint
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60