goal_constraints:
  - joint_constraints:
      - joint_name: shoulder_pan_joint
        position: -2.166410834058593
      - joint_name: shoulder_lift_joint
        position: -2.034664821321009
      - joint_name: elbow_joint
        position: -1.285184309422081
      - joint_name: wrist_1_joint
        position: -2.965353313664441
      - joint_name: wrist_2_joint
        position: -1.522448137740515
      - joint_name: wrist_3_joint
        position: -3.139173739341847
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    position: [-2.082947046014217, -2.543468873739722, -1.723794060603535, -2.014945589500359, -1.439906415830159, -3.139602446601085, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
group_name: manipulator
planner_id: BKPIECEGood