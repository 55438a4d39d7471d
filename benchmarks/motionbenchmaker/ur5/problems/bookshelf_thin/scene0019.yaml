name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.017067785498, 0.3023023775343011, 0.4400000000000001]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547665]
    - id: Can10
      primitive_poses:
        - position: [0.7222230601968155, 0.2448689313034897, 1.44]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547665]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6892202371967801, 0.3779349819067573, 0.4400000000000001]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547665]
    - primitive_poses:
        - position: [1.077877381915764, 0.05712053857216791, 0.6900000000000001]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547665]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.1212572282222091, 0.9926211183547665]
          position: [0.8222302244692572, -0.1583559195449294, 0.6900000000000001]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1212572282222091, 0.9926211183547665]
          position: [0.9790451298511009, 0.4556081908089846, 0.9400000000000001]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6518385219313367, 0.5286565494266957, 0.9400000000000001]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547665]
    - primitive_poses:
        - position: [1.125575492656546, -0.1351963192162207, 1.19]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547665]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.8205963262339309, -0.1517681077913017, 1.19]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547665]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.017718399139715, 0.2996791295845257, 1.44]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547665]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.1212572282222091, 0.9926211183547664]
          position: [1.356318299972767, -0.2347183533311748, 0.82]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.11559332899971, 0.7358750158765595, 0.82]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547664]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.1212572282222091, 0.9926211183547664]
          position: [0.7739622784481262, -0.3791533359150089, 0.82]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5332373074750695, 0.5914400332927254, 0.82]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547664]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9447778037239181, 0.1783608399807753, 0.35]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547664]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9447778037239181, 0.1783608399807753, 0.85]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547664]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9447778037239181, 0.1783608399807753, 0.6]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547664]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9447778037239181, 0.1783608399807753, 1.1]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547664]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9447778037239181, 0.1783608399807753, 1.35]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547664]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9447778037239181, 0.1783608399807753, 1.6]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547664]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.9447778037239181, 0.1783608399807753, 0.9]
          orientation: [0, 0, 0.1212572282222091, 0.9926211183547664]