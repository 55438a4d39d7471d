allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -1.616106935774293
        joint_name: shoulder_pan_joint
      - position: -2.679349733577066
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -1.350179666508432
      - position: -0.6906449589331175
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 1.570397024952326
      - position: 0.01116500580116792
        joint_name: wrist_3_joint
max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator