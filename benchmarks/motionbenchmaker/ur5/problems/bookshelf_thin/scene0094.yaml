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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
          position: [-0.6482469460968023, 0.9301176276035404, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitive_poses:
        - position: [-0.5839278459202001, 0.6264871370364715, 1.44]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.4470473005442588, 0.6956657127821037, 0.4400000000000001]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.3454921521071767, 1.083128016266456, 0.6900000000000001]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
    - primitive_poses:
        - position: [-0.1836978740583807, 0.8287608739511807, 0.6900000000000001]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
          position: [-0.8390426034617772, 0.833690689803799, 0.9400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitive_poses:
        - position: [-0.713343984191083, 0.5610810261863824, 0.9400000000000001]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1027345157189166, 1.205816214874901, 1.19]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.2271145938926975, 0.8068183339544553, 1.19]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.7066797796865898, 0.9005860371688232, 1.44]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
    - primitive_poses:
        - position: [-0.1286949490988989, 1.416787282412289, 0.82]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.021188285372585, 0.9657267047654887, 0.82]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
    - primitive_poses:
        - position: [0.1419413974891812, 0.881291280648077, 0.82]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.750551938784505, 0.4302307030012768, 0.82]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
    - primitive_poses:
        - position: [-0.439623443941702, 0.9235089927067828, 0.35]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.439623443941702, 0.9235089927067828, 0.85]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
    - primitive_poses:
        - position: [-0.439623443941702, 0.9235089927067828, 0.6]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
          position: [-0.439623443941702, 0.9235089927067828, 1.1]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.439623443941702, 0.9235089927067828, 1.35]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
          position: [-0.439623443941702, 0.9235089927067828, 1.6]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.439623443941702, 0.9235089927067828, 0.9]
          orientation: [0, 0, 0.8517806576950431, 0.5238985695500609]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]