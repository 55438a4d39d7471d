world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.061010210590865, 0.3397994370461446, 0.4400000000000001]
          orientation: [0, 0, 0.03245682450926177, 0.999473138479857]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.03245682450926177, 0.999473138479857]
          position: [0.7578027527376593, 0.3793902916829273, 1.44]
      id: Can10
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.7625828210586691, 0.3058693640595766, 0.4400000000000001]
          orientation: [0, 0, 0.03245682450926177, 0.999473138479857]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [1.091234358227831, -0.1250699375458493, 0.6900000000000001]
          orientation: [0, 0, 0.03245682450926177, 0.999473138479857]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8021843494167468, -0.3032309467855996, 0.6900000000000001]
          orientation: [0, 0, 0.03245682450926177, 0.999473138479857]
    - primitive_poses:
        - position: [1.057079317818132, 0.400259427077867, 0.9400000000000001]
          orientation: [0, 0, 0.03245682450926177, 0.999473138479857]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.03245682450926177, 0.999473138479857]
          position: [0.7745740928707502, 0.1214348815788587, 0.9400000000000001]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.03245682450926177, 0.999473138479857]
          position: [1.092126332303844, -0.1387891476241374, 1.19]
    - primitive_poses:
        - orientation: [0, 0, 0.03245682450926177, 0.999473138479857]
          position: [0.7961202669059464, -0.2099609469784858, 1.19]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.03245682450926177, 0.999473138479857]
          position: [1.064398411276788, 0.2876864460438426, 1.44]
    - primitive_poses:
        - orientation: [0, 0, 0.03245682450926175, 0.9994731384798569]
          position: [1.316558474401693, -0.5080784773772202, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_bl
    - primitive_poses:
        - position: [1.25167902588697, 0.4898146317083299, 0.82]
          orientation: [0, 0, 0.03245682450926175, 0.9994731384798569]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.7178226089503631, -0.5470061464860544, 0.82]
          orientation: [0, 0, 0.03245682450926175, 0.9994731384798569]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.03245682450926175, 0.9994731384798569]
          position: [0.6529431604356395, 0.4508869625994957, 0.82]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9847508174186663, -0.02859575738886229, 0.35]
          orientation: [0, 0, 0.03245682450926175, 0.9994731384798569]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9847508174186663, -0.02859575738886229, 0.85]
          orientation: [0, 0, 0.03245682450926175, 0.9994731384798569]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.03245682450926175, 0.9994731384798569]
          position: [0.9847508174186663, -0.02859575738886229, 0.6]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_top
      primitive_poses:
        - position: [0.9847508174186663, -0.02859575738886229, 1.1]
          orientation: [0, 0, 0.03245682450926175, 0.9994731384798569]
    - primitive_poses:
        - position: [0.9847508174186663, -0.02859575738886229, 1.35]
          orientation: [0, 0, 0.03245682450926175, 0.9994731384798569]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.03245682450926175, 0.9994731384798569]
          position: [0.9847508174186663, -0.02859575738886229, 1.6]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.9847508174186663, -0.02859575738886229, 0.9]
          orientation: [0, 0, 0.03245682450926175, 0.9994731384798569]
name: ""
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: ur5_robotiq85