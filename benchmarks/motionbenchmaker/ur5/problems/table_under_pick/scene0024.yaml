world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.1912201268032444, 0.7723320220768957, 1.284093075709446]
          orientation: [0, 0, 0.573394327336746, 0.8192795282307745]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.1795650839361914, 0.98374609561156]
          position: [-0.3261956776243258, 0.7703860786472307, 1.334093075709446]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitive_poses:
        - position: [0.4592572069848163, 1.292332794342913, 1.334093075709446]
          orientation: [0, 0, 0.4082621964893613, 0.9128647100845131]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [0, 0, 0.6803902031752079, 0.7328500333787257]
          position: [0.4334787361518535, 0.9163285325991528, 1.384093075709446]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [-0.1076266459930438, 0.6987729956433486, 1.384093075709446]
          orientation: [0, 0, -0.08596370771390763, 0.9962982690721077]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitive_poses:
        - orientation: [0, 0, 0.5105475207764124, 0.8598495385990848]
          position: [0.3679057459305559, 0.5092616669044379, 1.384093075709446]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.9805344435765045, 0.1963471541940819]
          position: [0.01489180325125994, 0.9618197976016168, 1.384093075709446]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.3788683471985705, 1.682140175837831, 0.8340930757094455]
          orientation: [0, 0, 0.573394327336746, 0.8192795282307745]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.573394327336746, 0.8192795282307745]
          position: [-0.6870624488790434, 0.8365537546546578, 0.8340930757094455]
    - primitive_poses:
        - orientation: [0, 0, 0.573394327336746, 0.8192795282307745]
          position: [1.218350448369645, 1.099995761552493, 0.8340930757094455]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.910156346689172, 0.25440934036932, 0.8340930757094455]
          orientation: [0, 0, 0.573394327336746, 0.8192795282307745]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.573394327336746, 0.8192795282307745]
          position: [0.2656439997453007, 0.9682747581035752, 1.184093075709445]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
robot_model_name: ur5_robotiq85