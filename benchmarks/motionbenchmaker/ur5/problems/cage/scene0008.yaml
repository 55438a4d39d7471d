world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - position: [0.08390123577862607, 0.8122120729843361, 0.651936524521837]
          orientation: [0, 0, 0.6243705695949919, 0.7811282812852351]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6243705695949919, 0.7811282812852351]
          position: [0.08390123577862607, 0.8122120729843361, 0.571936524521837]
    - primitive_poses:
        - orientation: [0, 0, 0.6243705695949919, 0.7811282812852351]
          position: [0.1610142100551639, 1.153611529923309, 0.9319365245218368]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6243705695949919, 0.7811282812852351]
          position: [0.09491737496098862, 0.8609834239756179, 1.281936524521837]
    - id: side_frontA
      primitive_poses:
        - orientation: [0, 0, 0.6243705695949919, 0.7811282812852351]
          position: [0.00678826150208825, 0.4708126160453625, 0.7319365245218369]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - position: [0.00678826150208825, 0.4708126160453625, 1.031936524521837]
          orientation: [0, 0, 0.6243705695949919, 0.7811282812852351]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.4253006927175996, 0.7350990987077982, 0.9319365245218368]
          orientation: [0, 0, 0.6243705695949919, 0.7811282812852351]
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6243705695949919, 0.7811282812852351]
          position: [-0.2574982211603474, 0.8893250472608737, 0.9319365245218368]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: ur5_robotiq85
allowed_collision_matrix:
  entry_values:
    - [false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false]
    - [false, false, false, false, true, true, true, true, true, true, true, true, true, true, true, false, false, true, true, true]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, false]
    - [false, false, true, false, false, false, true, false, false, false, false, false, false, false, false, false, false, false, false, true]
    - [false, false, true, false, false, false, true, false, false, false, false, false, false, false, false, false, false, false, false, true]
    - [false, false, true, false, true, true, false, true, true, true, true, true, true, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, false, true, true, true, true, true, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, false, true, true, true, true, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, true, false, true, true, true, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, true, true, false, true, true, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, true, true, true, false, true, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, true, true, true, true, false, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, true, true, true, true, true, false, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, true, true, true, true, true, true, false, false, false, true, true, true]
    - [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false]
    - [false, false, false, true, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false]
    - [false, false, true, true, false, false, true, true, true, true, true, true, true, true, true, false, false, false, true, true]
    - [false, false, true, false, false, false, true, true, true, true, true, true, true, true, true, false, false, true, false, true]
    - [false, false, true, false, true, true, true, true, true, true, true, true, true, true, true, false, false, true, true, false]
  entry_names: [base_link, box_link, ee_link, forearm_link, fts_robotside, fts_toolside, robotiq_85_base_link, robotiq_85_left_finger_link, robotiq_85_left_finger_tip_link, robotiq_85_left_inner_knuckle_link, robotiq_85_left_knuckle_link, robotiq_85_right_finger_link, robotiq_85_right_finger_tip_link, robotiq_85_right_inner_knuckle_link, robotiq_85_right_knuckle_link, shoulder_link, upper_arm_link, wrist_1_link, wrist_2_link, wrist_3_link]
name: ""