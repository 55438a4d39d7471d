fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
robot_model_name: ur5_robotiq85
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
          position: [0.6349977407683762, 0.9038976316955231, 0.4400000000000001]
      id: Can1
    - id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
          position: [0.3556423622991804, 0.7256756507116714, 1.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
          position: [0.1808701002045655, 0.8363038282610793, 0.4400000000000001]
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
          position: [1.053933806259779, 0.6387174888079559, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8444151023510328, 0.4162899574688017, 0.6900000000000001]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
      id: Can4
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
          position: [0.6362149557786889, 0.903127153150113, 0.9400000000000001]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4309809494341966, 0.6779874735718567, 0.9400000000000001]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8292856153662118, 0.7809163689418794, 1.19]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
    - primitive_poses:
        - position: [0.8190346628888669, 0.432355388730328, 1.19]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.334916783354552, 1.093844303084379, 1.44]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.210908793967231, 0.7760544992020424, 0.82]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
    - primitive_poses:
        - position: [0.365956609653312, 1.310896350802248, 0.82]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8900036830071074, 0.2690831886136907, 0.82]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.04505149869318811, 0.8039250402138968, 0.82]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - position: [0.6279801463302095, 0.7899897697079695, 0.35]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
    - primitive_poses:
        - position: [0.6279801463302095, 0.7899897697079695, 0.85]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6279801463302095, 0.7899897697079695, 0.6]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6279801463302095, 0.7899897697079695, 1.1]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
    - primitive_poses:
        - position: [0.6279801463302095, 0.7899897697079695, 1.35]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6279801463302095, 0.7899897697079695, 1.6]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6279801463302095, 0.7899897697079695, 0.9]
          orientation: [0, 0, 0.4822645272046214, 0.8760256422046692]