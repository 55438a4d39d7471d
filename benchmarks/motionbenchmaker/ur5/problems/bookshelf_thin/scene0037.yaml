fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""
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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6372741662497976, 0.7706371630220189]
          position: [-0.1791467159188063, 1.253260940155216, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6372741662497976, 0.7706371630220189]
          position: [-0.2320716962719489, 0.957945926788324, 1.44]
      id: Can10
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1168298969478993, 0.8912487663739979, 0.4400000000000001]
          orientation: [0, 0, 0.6372741662497976, 0.7706371630220189]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [0.3991598045892961, 1.142709989639277, 0.6900000000000001]
          orientation: [0, 0, 0.6372741662497976, 0.7706371630220189]
    - primitive_poses:
        - orientation: [0, 0, 0.6372741662497976, 0.7706371630220189]
          position: [0.4352472281948507, 0.8303790763708984, 0.6900000000000001]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.6372741662497976, 0.7706371630220189]
          position: [-0.007374640393606229, 1.220424432960515, 0.9400000000000001]
    - primitive_poses:
        - position: [-0.03750284206623619, 0.9207515134271533, 0.9400000000000001]
          orientation: [0, 0, 0.6372741662497976, 0.7706371630220189]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.6372741662497976, 0.7706371630220189]
          position: [0.4998252695828567, 1.123466452787246, 1.19]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
    - primitive_poses:
        - position: [0.5414979043308166, 0.8100678524381782, 1.19]
          orientation: [0, 0, 0.6372741662497976, 0.7706371630220189]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6372741662497976, 0.7706371630220189]
          position: [-0.1526576395054809, 1.248197202376141, 1.44]
    - primitive_poses:
        - orientation: [0, 0, 0.6372741662497974, 0.7706371630220189]
          position: [0.7563942093597659, 1.27804145147188, 0.82]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.6372741662497974, 0.7706371630220189]
          position: [-0.2258201017321668, 1.465804725533131, 0.82]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6372741662497974, 0.7706371630220189]
          position: [0.6437362449230151, 0.6887128648167202, 0.82]
      id: leg_fl
    - primitive_poses:
        - orientation: [0, 0, 0.6372741662497974, 0.7706371630220189]
          position: [-0.3384780661689176, 0.8764761388779714, 0.82]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2089580715954241, 1.077258795174926, 0.35]
          orientation: [0, 0, 0.6372741662497974, 0.7706371630220189]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2089580715954241, 1.077258795174926, 0.85]
          orientation: [0, 0, 0.6372741662497974, 0.7706371630220189]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2089580715954241, 1.077258795174926, 0.6]
          orientation: [0, 0, 0.6372741662497974, 0.7706371630220189]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2089580715954241, 1.077258795174926, 1.1]
          orientation: [0, 0, 0.6372741662497974, 0.7706371630220189]
    - primitive_poses:
        - position: [0.2089580715954241, 1.077258795174926, 1.35]
          orientation: [0, 0, 0.6372741662497974, 0.7706371630220189]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2089580715954241, 1.077258795174926, 1.6]
          orientation: [0, 0, 0.6372741662497974, 0.7706371630220189]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.2089580715954241, 1.077258795174926, 0.9]
          orientation: [0, 0, 0.6372741662497974, 0.7706371630220189]
robot_model_name: ur5_robotiq85