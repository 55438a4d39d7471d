world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [-0.8649311449454551, 0.5166862633363797, 1.38]
          orientation: [0, 0, 0.9896693635281104, 0.1433685840547543]
    - primitive_poses:
        - position: [-0.5609305429256958, 0.8391368433331607, 1.38]
          orientation: [0, 0, 0.9896693635281104, 0.1433685840547543]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.6005293074648442, 0.0005467535538216661, 1.38]
          orientation: [0, 0, 0.9896693635281104, 0.1433685840547543]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9896693635281104, 0.1433685840547543]
          position: [-0.7645417791624791, 0.8559073092141914, 0.7799999999999999]
      id: Can4
    - primitive_poses:
        - orientation: [0, 0, 0.9896693635281104, 0.1433685840547543]
          position: [-0.7609125866753412, 0.163386802395647, 0.7799999999999999]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.54244343578909, 0.1968220262074027, 0.7799999999999999]
          orientation: [0, 0, 0.9896693635281104, 0.1433685840547543]
    - id: Can7
      primitive_poses:
        - position: [-0.7787236726730057, 0.8079859311713351, 1.08]
          orientation: [0, 0, 0.9896693635281104, 0.1433685840547543]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitive_poses:
        - position: [-0.5643742448811357, 0.8275003899109803, 1.08]
          orientation: [0, 0, 0.9896693635281104, 0.1433685840547543]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitive_poses:
        - orientation: [0, 0, 0.9896693635281104, 0.1433685840547543]
          position: [-0.3955654801605372, 0.6931305080482324, 1.08]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9896693635281103, 0.1433685840547543]
          position: [-0.9749083308081563, 0.4974593310334317, 0.6999999999999998]
      id: shelf_bottom
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.9749083308081563, 0.4974593310334317, 1]
          orientation: [0, 0, 0.9896693635281103, 0.1433685840547543]
      id: shelf_middle_bottom
    - primitive_poses:
        - position: [-0.9749083308081563, 0.4974593310334317, 1.3]
          orientation: [0, 0, 0.9896693635281103, 0.1433685840547543]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_middle_top
    - primitive_poses:
        - position: [-0.9749083308081563, 0.4974593310334317, 1.6]
          orientation: [0, 0, 0.9896693635281103, 0.1433685840547543]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.9896693635281103, 0.1433685840547543]
          position: [-0.8330208354767612, 0.9769047801395665, 0.82]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.9896693635281103, 0.1433685840547543]
          position: [-1.116795826139551, 0.01801388192729675, 0.82]
robot_model_name: ur5_robotiq85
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]