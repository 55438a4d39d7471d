fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.385991575365318, 0.9225023055510485]
          position: [0.6667369578099355, 0.7111958397170945, 1.325318141938238]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, 0.7759946458825719, 0.6307394942141977]
          position: [0.2881824165723741, 0.8847823225977312, 1.375318141938239]
    - primitive_poses:
        - position: [0.929534984012742, 1.0769434160296, 1.375318141938239]
          orientation: [0, 0, 0.6816776942245755, 0.7316525959748017]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.9570066883964544, 0.7851869241482836, 1.425318141938239]
          orientation: [0, 0, 0.4201599297338729, 0.9074500721505437]
    - primitive_poses:
        - position: [0.3133306191205596, 0.6655690703788284, 1.425318141938239]
          orientation: [0, 0, 0.3967178133948205, 0.9179406171072464]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1510533030895654, 0.9885256191043973]
          position: [0.7045643005959966, 0.469889784695716, 1.425318141938239]
    - primitive_poses:
        - orientation: [0, 0, 0.1045297501413428, 0.9945217601115566]
          position: [0.6617923837136639, 1.084167080909971, 1.425318141938239]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.5054264346195627, 1.746282451267793, 0.8753181419382385]
          orientation: [0, 0, 0.385991575365318, 0.9225023055510485]
    - primitive_poses:
        - orientation: [0, 0, 0.385991575365318, 0.9225023055510485]
          position: [-0.1263924721250375, 1.105341838511775, 0.8753181419382385]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.385991575365318, 0.9225023055510485]
          position: [1.716092036492039, 0.5528467385279923, 0.8753181419382385]
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.385991575365318, 0.9225023055510485]
          position: [1.084273129747439, -0.0880938742280247, 0.8753181419382385]
    - id: table_top
      primitive_poses:
        - position: [0.7948497821835008, 0.8290942885198838, 1.225318141938238]
          orientation: [0, 0, 0.385991575365318, 0.9225023055510485]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
name: ""
robot_model_name: ur5_robotiq85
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