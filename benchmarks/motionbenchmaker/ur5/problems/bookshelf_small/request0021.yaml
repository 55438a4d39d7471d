max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.154067824432983
        joint_name: shoulder_pan_joint
      - position: -0.1042543458549828
        joint_name: shoulder_lift_joint
      - position: -1.635671015800808
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -1.396863065509352
      - joint_name: wrist_2_joint
        position: -1.991143061209304
      - position: 0.004190769475579644
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: manipulator
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]