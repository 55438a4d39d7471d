allowed_planning_time: 60
group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
goal_constraints:
  - joint_constraints:
      - position: -2.790736904545981
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.908863894508686
      - position: -0.7463329563024659
        joint_name: elbow_joint
      - position: -1.056258005262291
        joint_name: wrist_1_joint
      - position: 1.576947778866568
        joint_name: wrist_2_joint
      - position: 0.1015757517442933
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0