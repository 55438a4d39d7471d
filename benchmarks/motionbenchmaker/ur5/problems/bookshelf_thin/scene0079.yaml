name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
          position: [-1.046251283505609, 0.2824396757029989, 0.4400000000000001]
    - primitive_poses:
        - position: [-0.8679847658521752, -0.07094525595875631, 1.44]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
          position: [-0.7708730983915352, 0.163326858137202, 0.4400000000000001]
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
          position: [-0.853393497854863, 0.7476896538539535, 0.6900000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.6696060676156403, 0.4076233675932343, 0.6900000000000001]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-1.120569770936544, 0.1031538120974175, 0.9400000000000001]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
          position: [-0.8629960104379497, -0.05891038612118557, 0.9400000000000001]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.8235594492266974, 0.8196612904958098, 1.19]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.6397189832528326, 0.4797229476017546, 1.19]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.077005903391767, 0.2082472536454962, 1.44]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.9828066910027208, 0.9577833271587943, 0.82]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.365735741606348, 0.03400557130850074, 0.82]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.4285400374925448, 0.7280258967966178, 0.82]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - primitive_poses:
        - position: [-0.8114690880961722, -0.1957518590536758, 0.82]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.8971378895494465, 0.3810157340525592, 0.35]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.8971378895494465, 0.3810157340525592, 0.85]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.8971378895494465, 0.3810157340525592, 0.6]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.8971378895494465, 0.3810157340525592, 1.1]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.8971378895494465, 0.3810157340525592, 1.35]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.8971378895494465, 0.3810157340525592, 1.6]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.8971378895494465, 0.3810157340525592, 0.9]
          orientation: [0, 0, 0.9807593374142032, 0.1952207009383309]