max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.252125247117898
        joint_name: shoulder_pan_joint
      - position: -2.519043190953265
        joint_name: shoulder_lift_joint
      - joint_name: elbow_joint
        position: -0.892961687995144
      - position: 0.2637659422812249
        joint_name: wrist_1_joint
      - joint_name: wrist_2_joint
        position: 2.098091545868312
      - joint_name: wrist_3_joint
        position: 0.005165985800325192
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: manipulator
max_velocity_scaling_factor: 0
allowed_planning_time: 60