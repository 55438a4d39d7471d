name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
          position: [0.1856396081687728, 1.139684607545846, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
          position: [-0.02140922540700044, 0.8772357201616261, 1.44]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
          position: [0.08835477877515049, 0.8537194623087269, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
          position: [0.5287559592574235, 1.066174055103202, 0.6900000000000001]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
          position: [0.5792088481328121, 0.7485570190363013, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - position: [0.008141606316720007, 1.177712454753392, 0.9400000000000001]
          orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
          position: [-0.1977162423663966, 0.9150084062346699, 0.9400000000000001]
    - primitive_poses:
        - position: [0.4535639617221609, 1.082283474722948, 1.19]
          orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3162287483496216, 0.8048988761210701, 1.19]
          orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2114808438784081, 1.134148282894489, 1.44]
          orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
          position: [0.8099563760233965, 1.210467152793106, 0.82]
    - primitive_poses:
        - position: [-0.167854433139421, 1.419957060627246, 0.82]
          orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6842624313229125, 0.6237806672954154, 0.82]
          orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
          position: [-0.293548377839905, 0.8332705751295553, 0.82]
    - primitive_poses:
        - position: [0.2582039990917457, 1.02186886396133, 0.35]
          orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
          position: [0.2582039990917457, 1.02186886396133, 0.85]
    - primitive_poses:
        - position: [0.2582039990917457, 1.02186886396133, 0.6]
          orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.2582039990917457, 1.02186886396133, 1.1]
          orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.2582039990917457, 1.02186886396133, 1.35]
          orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.2582039990917457, 1.02186886396133, 1.6]
          orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.6286931255254269, 0.7776534921911364]
          position: [0.2582039990917457, 1.02186886396133, 0.9]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: ur5_robotiq85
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