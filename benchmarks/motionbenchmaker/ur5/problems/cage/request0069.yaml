start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.1313289547249514
        joint_name: shoulder_pan_joint
      - position: -0.5159218063960298
        joint_name: shoulder_lift_joint
      - position: 1.126892955368719
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: -2.176051395367322
      - position: -1.568580376917916
        joint_name: wrist_2_joint
      - joint_name: wrist_3_joint
        position: -0.07639936454396637
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: manipulator