start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: -0.4052421688166107
        joint_name: shoulder_pan_joint
      - position: -0.4404125156569302
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.17019917784243
      - joint_name: wrist_1_joint
        position: -2.298042571161762
      - position: -1.579933384417286
        joint_name: wrist_2_joint
      - position: 0.07612147161886326
        joint_name: wrist_3_joint
planner_id: BKPIECEGood