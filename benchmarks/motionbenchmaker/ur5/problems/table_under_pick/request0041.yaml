allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.88868829655862
      - position: -2.318963967228626
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -0.627399476376272
      - position: 2.943635051212157
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.557927473128861
      - joint_name: wrist_3_joint
        position: 3.140570666552653
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-0.1135567017112764, -0.3441604766360685, 1.577318258657262, 1.910887492241886, -1.211959215281952, 0.0004985545656308806, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0