group_name: manipulator
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: 0.7359576446239174
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.3104545013322463
      - position: 0.63320914718459
        joint_name: elbow_joint
      - position: -1.894282745877393
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: -1.566531003424383
      - joint_name: wrist_3_joint
        position: 0.254170778879999
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]