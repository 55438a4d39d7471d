max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
group_name: manipulator
start_state:
  joint_state:
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -1.595484417459003
      - position: -1.583411950973514
        joint_name: shoulder_lift_joint
      - position: -1.129839078417676
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -0.4170345887490025
      - joint_name: wrist_2_joint
        position: 0.153121780177375
      - position: -0.009844313587225323
        joint_name: wrist_3_joint
allowed_planning_time: 60
max_acceleration_scaling_factor: 0