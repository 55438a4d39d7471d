start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14, 0, 0, 0, 0, 0, 0]
group_name: manipulator
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.02061309449069489
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.121883153023276
      - joint_name: elbow_joint
        position: 0.7700830633300778
      - joint_name: wrist_1_joint
        position: 0.3918402700558412
      - joint_name: wrist_2_joint
        position: 0.2253954807216154
      - joint_name: wrist_3_joint
        position: 3.102546677057441
planner_id: BKPIECEGood