planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [-1.155890956528901, -0.7241450458010185, 1.790752794615633, -1.069475556602127, 1.238880724348803, -3.139972899686307, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.135125110842916
      - joint_name: shoulder_lift_joint
        position: -1.017187902372039
      - position: 1.013135892898627
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 0.0009708153739645007
      - position: 1.257469546915922
        joint_name: wrist_2_joint
      - position: 3.140198141623182
        joint_name: wrist_3_joint
allowed_planning_time: 60
group_name: manipulator
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0