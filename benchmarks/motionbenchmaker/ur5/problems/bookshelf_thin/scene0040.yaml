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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
          position: [-0.9868464437868337, 0.4532723696340507, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
          position: [-0.558372950756062, 0.4559295454671153, 1.44]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - primitive_poses:
        - orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
          position: [-0.5600149207982975, 0.4542993358261939, 0.4400000000000001]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
          position: [-0.4328788776881417, 1.003272213591235, 0.6900000000000001]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
          position: [-0.1603390480101142, 0.8511125810763502, 0.6900000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - position: [-0.8645563253979464, 0.5746866006242655, 0.9400000000000001]
          orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
    - primitive_poses:
        - position: [-0.7937954669812135, 0.2221932130321344, 0.9400000000000001]
          orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.4127133307126319, 1.023293327404721, 1.19]
          orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
    - primitive_poses:
        - orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
          position: [-0.3218622465691579, 0.6907462718561592, 1.19]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
      primitive_poses:
        - position: [-0.9447764196759476, 0.4950410725550808, 1.44]
          orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
    - primitive_poses:
        - position: [-0.4753575781361263, 1.242929381673471, 0.82]
          orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_bl
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
          position: [-1.185001158313199, 0.5383685332625855, 0.82]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fl
      primitive_poses:
        - orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
          position: [-0.05262106908959474, 0.8171432335672277, 0.82]
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
          position: [-0.7622646492666671, 0.1125823851563419, 0.82]
    - primitive_poses:
        - orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
          position: [-0.6188111137013967, 0.6777558834149066, 0.35]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_bottom
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.6188111137013967, 0.6777558834149066, 0.85]
          orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
      id: shelf_middle
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6188111137013967, 0.6777558834149066, 0.6]
          orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6188111137013967, 0.6777558834149066, 1.1]
          orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6188111137013967, 0.6777558834149066, 1.35]
          orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6188111137013967, 0.6777558834149066, 1.6]
          orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
      id: shelf_top_top
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert
      primitive_poses:
        - position: [-0.6188111137013967, 0.6777558834149066, 0.9]
          orientation: [0, 0, 0.923190351014049, 0.3843430444206805]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]