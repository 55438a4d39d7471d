goal_constraints:
  - joint_constraints:
      - position: 1.151217214942174
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.122888288015725
      - joint_name: elbow_joint
        position: 0.9252555168385737
      - joint_name: wrist_1_joint
        position: 0.1948570909485831
      - joint_name: wrist_2_joint
        position: 1.533443578239485
      - position: 3.141115132189871
        joint_name: wrist_3_joint
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.050227547074498, -0.9297485754583953, 1.821694090537191, -0.891059472414589, 1.43279870487026, 3.140170619230138, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0