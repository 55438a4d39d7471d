world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9943431727033174, 0.1062151349775588]
          position: [-0.8510840487478645, 0.1120892752167087, 1.294734478445031]
    - primitive_poses:
        - position: [-0.8240849599920314, -0.1929668716167781, 1.344734478445031]
          orientation: [0, 0, 0.9351951537793977, 0.3541327778496773]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.9928039320829923, 0.1197512106016022]
          position: [-1.299946363253903, 0.173406416921973, 1.344734478445031]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.9242093437354593, 0.3818862251405147]
          position: [-0.9944518007562437, 0.4632059234571054, 1.394734478445031]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [-0.8075779707997847, -0.1151732313257487, 1.394734478445031]
          orientation: [0, 0, 0.9469084819663763, 0.3215032298129101]
      id: Object3
    - primitive_poses:
        - orientation: [-0, -0, -0.9679451279505528, 0.2511617591847696]
          position: [-0.6719230957921746, 0.3423863108519207, 1.394734478445031]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [-1.087255567493877, 0.01351892211385419, 1.394734478445031]
          orientation: [0, 0, 0.9399013811536192, 0.3414460333720679]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9943431727033173, 0.1062151349775587]
          position: [-1.692077864628209, -0.5299644491133539, 0.8447344784450306]
    - primitive_poses:
        - position: [-0.8123848434451503, -0.7200701788582082, 0.8447344784450306]
          orientation: [0, 0, 0.9943431727033173, 0.1062151349775587]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.9943431727033173, 0.1062151349775587]
          position: [-1.332989263999039, 1.131677924232423, 0.8447344784450306]
    - primitive_poses:
        - position: [-0.4532962428159809, 0.9415721944875683, 0.8447344784450306]
          orientation: [0, 0, 0.9943431727033173, 0.1062151349775587]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-1.072687053722095, 0.2058038726871073, 1.19473447844503]
          orientation: [0, 0, 0.9943431727033173, 0.1062151349775587]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85