max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [-2.182832177508872, -2.769789513089109, -1.611140132865926, 1.242388476392006, 1.226788640813793, -0.0002187625225032978, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.187673018570639
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -2.060396091610907
      - position: -1.02287618701562
        joint_name: elbow_joint
      - joint_name: wrist_1_joint
        position: 3.084918769032169
      - position: -1.233953468760905
        joint_name: wrist_2_joint
      - position: 3.138976175791214
        joint_name: wrist_3_joint
allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: manipulator