planner_id: BKPIECEGood
group_name: manipulator
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.03750550653820955
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.9267666860544886
      - joint_name: elbow_joint
        position: 0.6122192265499483
      - joint_name: wrist_1_joint
        position: 0.3175527814294546
      - position: 1.367188175858597
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -3.140595339266891
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-2.774856901874659, -2.660579482519181, -1.582346223179292, 1.098335599401298, 1.371219456489967, 0.003026278262314371, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2