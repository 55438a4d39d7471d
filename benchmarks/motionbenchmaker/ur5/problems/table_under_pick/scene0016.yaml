fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.3972847004280651, 0.9176954106923401]
          position: [0.6320554579179015, 0.6304039045468458, 1.241381663253687]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - position: [0.2987271328024939, 0.9096814498431632, 1.291381663253687]
          orientation: [0, 0, 0.8836848666893022, 0.4680823179573335]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, 0.4539074733763029, 0.8910488233610664]
          position: [0.9416786091899226, 0.9456442854596796, 1.291381663253687]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitive_poses:
        - position: [0.9779668652551918, 0.7494317087154491, 1.341381663253687]
          orientation: [0, 0, 0.3406608735375402, 0.9401862417843819]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - position: [0.2871186085515499, 0.6854544624904184, 1.341381663253687]
          orientation: [0, 0, 0.8317988841289846, 0.5550771264984499]
    - primitive_poses:
        - position: [0.7200888854631828, 0.4330116359091876, 1.341381663253687]
          orientation: [0, 0, 0.3635167577105404, 0.9315876592482407]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.6828789494187719, 0.7305315465061825]
          position: [0.671375453021773, 0.8477316444230346, 1.341381663253687]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.4690145309183389, 1.713134429678323, 0.7913816632536871]
          orientation: [0, 0, 0.3972847004280651, 0.9176954106923401]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.3972847004280651, 0.9176954106923401]
          position: [-0.1468822293320698, 1.056879006300313, 0.7913816632536871]
    - primitive_poses:
        - position: [1.708608108410135, 0.5497738825386618, 0.7913816632536871]
          orientation: [0, 0, 0.3972847004280651, 0.9176954106923401]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [1.092711348159726, -0.1064815408393479, 0.7913816632536871]
          orientation: [0, 0, 0.3972847004280651, 0.9176954106923401]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.7808629395390324, 0.8033264444194873, 1.141381663253687]
          orientation: [0, 0, 0.3972847004280651, 0.9176954106923401]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]