planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: manipulator
num_planning_attempts: 2
max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.478465310866493
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.9456821624739257
      - joint_name: elbow_joint
        position: 1.080718550809399
      - joint_name: wrist_1_joint
        position: -0.1348428628189557
      - joint_name: wrist_2_joint
        position: 1.363062443257816
      - joint_name: wrist_3_joint
        position: 3.141066912576412
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [-1.509646625259226, -0.5707703958504571, 1.75301437132074, -1.184464620754916, 1.32863704326381, 3.139723917559008, 0, 0, 0, 0, 0, 0]