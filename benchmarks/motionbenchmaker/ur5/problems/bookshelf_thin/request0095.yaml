max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: manipulator
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: 0.8081113147572113
      - joint_name: shoulder_lift_joint
        position: 0.1075070665266279
      - joint_name: elbow_joint
        position: 1.183424388844592
      - joint_name: wrist_1_joint
        position: -1.283462211702692
      - position: 1.86079776594143
        joint_name: wrist_2_joint
      - position: -3.13450623291333
        joint_name: wrist_3_joint