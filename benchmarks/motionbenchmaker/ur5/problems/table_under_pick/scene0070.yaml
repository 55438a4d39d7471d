world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.9832943518152533, 0.1820225746664992]
          position: [-0.8091563358864198, 0.3051835457225575, 1.31136978128001]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [-0.8982905712610797, -0.08085370194957897, 1.36136978128001]
          orientation: [0, 0, 0.5938222599305151, 0.8045962488173904]
      id: Cube
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.9996566534885156, 0.02620257880709637]
          position: [-1.162773936552903, 0.4992982133416264, 1.36136978128001]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.841894425367542, 0.539642267187307]
          position: [-1.003517892232202, 0.5396036112675379, 1.41136978128001]
      id: Object2
    - primitive_poses:
        - orientation: [-0, -0, -0.8892749791073343, 0.4573729457823782]
          position: [-0.7001591364429322, 0.08739323880870942, 1.41136978128001]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.9985779432251902, 0.05331126807860485]
          position: [-0.5640073179157519, 0.4319547116632333, 1.41136978128001]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-1.006804056780762, 0.218360414439653, 1.41136978128001]
          orientation: [-0, -0, -0.9846615755402579, 0.1744751605661307]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9832943518152532, 0.1820225746664991]
          position: [-1.709886918437636, -0.3008758013615896, 0.8613697812800102]
      id: table_leg_left_back
    - primitive_poses:
        - orientation: [0, 0, 0.9832943518152532, 0.1820225746664991]
          position: [-0.8695249102764335, -0.6230429865919792, 0.8613697812800102]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-1.101348901891344, 1.286474658498458, 0.8613697812800102]
          orientation: [0, 0, 0.9832943518152532, 0.1820225746664991]
    - primitive_poses:
        - position: [-0.2609868937301418, 0.9643074732680685, 0.8613697812800102]
          orientation: [0, 0, 0.9832943518152532, 0.1820225746664991]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-0.9854369060838886, 0.3317158359532394, 1.21136978128001]
          orientation: [0, 0, 0.9832943518152532, 0.1820225746664991]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
allowed_collision_matrix:
  entry_names: [base_link, box_link, ee_link, forearm_link, fts_robotside, fts_toolside, robotiq_85_base_link, robotiq_85_left_finger_link, robotiq_85_left_finger_tip_link, robotiq_85_left_inner_knuckle_link, robotiq_85_left_knuckle_link, robotiq_85_right_finger_link, robotiq_85_right_finger_tip_link, robotiq_85_right_inner_knuckle_link, robotiq_85_right_knuckle_link, shoulder_link, upper_arm_link, wrist_1_link, wrist_2_link, wrist_3_link]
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
name: ""