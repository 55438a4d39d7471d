robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9575466815422425, 0.288278255627162]
          position: [-0.5226368558995053, 0.8520442519728597, 1.38]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [-0.4513035440810917, 0.5975105556024598, 1.38]
          orientation: [0, 0, 0.9575466815422425, 0.288278255627162]
    - primitive_poses:
        - orientation: [0, 0, 0.9575466815422425, 0.288278255627162]
          position: [-0.2117500690612247, 0.5970352657367939, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitive_poses:
        - position: [-0.952901181815456, 0.2022275656869714, 0.7799999999999999]
          orientation: [0, 0, 0.9575466815422425, 0.288278255627162]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitive_poses:
        - position: [-0.3950694098449187, 0.6824394622407574, 0.7799999999999999]
          orientation: [0, 0, 0.9575466815422425, 0.288278255627162]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.9575466815422425, 0.288278255627162]
          position: [-0.1887106334486541, 0.6318311082035993, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.9575466815422425, 0.288278255627162]
          position: [-0.5299436514730993, 0.841008994339326, 1.08]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9575466815422425, 0.288278255627162]
          position: [-0.7275446799945826, 0.1803109674817854, 1.08]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.3340363201244431, 0.4123496163396196, 1.08]
          orientation: [0, 0, 0.9575466815422425, 0.288278255627162]
      id: Can9
    - id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.9575466815422425, 0.2882782556271619]
          position: [-0.7958180603886811, 0.6205992395492081, 0.6999999999999998]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.7958180603886811, 0.6205992395492081, 1]
          orientation: [0, 0, 0.9575466815422425, 0.2882782556271619]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.7958180603886811, 0.6205992395492081, 1.3]
          orientation: [0, 0, 0.9575466815422425, 0.2882782556271619]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.9575466815422425, 0.2882782556271619]
          position: [-0.7958180603886811, 0.6205992395492081, 1.6]
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9575466815422425, 0.2882782556271619]
          position: [-0.5197781733521059, 1.037494886881769, 0.82]
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.9575466815422425, 0.2882782556271619]
          position: [-1.071857947425256, 0.2037035922166474, 0.82]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_right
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