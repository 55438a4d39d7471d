max_velocity_scaling_factor: 0
group_name: manipulator
allowed_planning_time: 60
start_state:
  joint_state:
    position: [1.12714874735301, -0.8492735198147081, 2.104324856982199, -1.253773148606946, 1.254291167969461, -3.140210922497973, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
goal_constraints:
  - joint_constraints:
      - position: 1.131710249341016
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.289273471094556
      - joint_name: elbow_joint
        position: 1.384487419335933
      - joint_name: wrist_1_joint
        position: -0.09710608508460211
      - position: 1.26177442827229
        joint_name: wrist_2_joint
      - position: 3.139357853956992
        joint_name: wrist_3_joint
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2