max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: manipulator
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.02507456192942238
        joint_name: shoulder_pan_joint
      - position: -0.5033640966514741
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 1.279747808380276
      - position: -2.340591352149905
        joint_name: wrist_1_joint
      - position: -1.569699423792215
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: 0.04363540967234701
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]