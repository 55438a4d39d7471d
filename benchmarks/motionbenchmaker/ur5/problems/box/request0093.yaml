max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: manipulator
goal_constraints:
  - joint_constraints:
      - position: -1.183762172669146
        joint_name: shoulder_pan_joint
      - position: -0.3910386048361528
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: 0.9267696805745644
      - joint_name: wrist_1_joint
        position: -2.109964990420928
      - position: -1.57098783056755
        joint_name: wrist_2_joint
      - position: 0.02201534056012385
        joint_name: wrist_3_joint
num_planning_attempts: 2
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]