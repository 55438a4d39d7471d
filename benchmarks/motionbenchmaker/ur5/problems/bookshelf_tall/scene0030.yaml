robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5182345307783953, 0.8552385463184506]
          position: [0.7535370470247712, 0.7764254014515157, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.1345243009218971, 0.8740304966444372, 1.38]
          orientation: [0, 0, 0.5182345307783953, 0.8552385463184506]
      id: Can2
    - primitive_poses:
        - position: [0.6034258896606906, 0.4035597561091742, 1.38]
          orientation: [0, 0, 0.5182345307783953, 0.8552385463184506]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [0.6038808903605857, 0.8545713027841315, 0.7799999999999999]
          orientation: [0, 0, 0.5182345307783953, 0.8552385463184506]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.5182345307783953, 0.8552385463184506]
          position: [0.5942983355133473, 0.6339504548784008, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - primitive_poses:
        - orientation: [0, 0, 0.5182345307783953, 0.8552385463184506]
          position: [0.2917745580913155, 0.5662946194776585, 0.7799999999999999]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5182345307783953, 0.8552385463184506]
          position: [0.5445382239857408, 0.8855582414755268, 1.08]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3977219554721393, 0.7365966723239892, 1.08]
          orientation: [0, 0, 0.5182345307783953, 0.8552385463184506]
    - primitive_poses:
        - position: [-0.05007329624294732, 0.7447971902440285, 1.08]
          orientation: [0, 0, 0.5182345307783953, 0.8552385463184506]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.5182345307783952, 0.8552385463184506]
          position: [0.5714936379626202, 0.9842952262407203, 0.6999999999999998]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.5182345307783952, 0.8552385463184506]
          position: [0.5714936379626202, 0.9842952262407203, 1]
    - primitive_poses:
        - position: [0.5714936379626202, 0.9842952262407203, 1.3]
          orientation: [0, 0, 0.5182345307783952, 0.8552385463184506]
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.5182345307783952, 0.8552385463184506]
          position: [0.5714936379626202, 0.9842952262407203, 1.6]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.014707784717559, 0.7528622551318236, 0.82]
          orientation: [0, 0, 0.5182345307783952, 0.8552385463184506]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.1282794912076812, 1.215728197349617, 0.82]
          orientation: [0, 0, 0.5182345307783952, 0.8552385463184506]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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