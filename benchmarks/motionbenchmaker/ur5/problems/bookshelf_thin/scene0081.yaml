name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
          position: [-0.9192925253761319, 0.7495559670304901, 0.4400000000000001]
    - primitive_poses:
        - position: [-0.6638123080340982, 0.5765241389259486, 1.44]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
    - primitive_poses:
        - orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
          position: [-0.754246366742484, 0.4940550168262334, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.5719087369838518, 1.066344093866248, 0.6900000000000001]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
          position: [-0.4027508499286452, 0.8145927335629802, 0.6900000000000001]
    - id: Can5
      primitive_poses:
        - position: [-1.038572237050336, 0.6407817590985111, 0.9400000000000001]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
          position: [-0.8996887388999151, 0.3614224122607241, 0.9400000000000001]
      id: Can6
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
          position: [-0.5899783745830972, 1.04986593098433, 1.19]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.3187077127413089, 0.8912338115079077, 1.19]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can9
      primitive_poses:
        - position: [-1.027086109099272, 0.6512562518059961, 1.44]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitive_poses:
        - position: [-0.5724649199449958, 1.336510727852716, 0.82]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-1.311361617001695, 0.6626920051396259, 0.82]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
    - id: leg_fl
      primitive_poses:
        - position: [-0.1681736863171417, 0.8931727096186965, 0.82]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-0.907070383373841, 0.2193539869056061, 0.82]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
      id: leg_fr
    - id: shelf_bottom
      primitive_poses:
        - position: [-0.7397676516594184, 0.777932357379161, 0.35]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [-0.7397676516594184, 0.777932357379161, 0.85]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7397676516594184, 0.777932357379161, 0.6]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7397676516594184, 0.777932357379161, 1.1]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7397676516594184, 0.777932357379161, 1.35]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
    - primitive_poses:
        - position: [-0.7397676516594184, 0.777932357379161, 1.6]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - position: [-0.7397676516594184, 0.777932357379161, 0.9]
          orientation: [0, 0, 0.9148275036073987, 0.403844820003247]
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