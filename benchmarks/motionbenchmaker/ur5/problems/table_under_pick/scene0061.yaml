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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.6588155690605418, 0.6763439340684589, 1.235800493483159]
          orientation: [0, 0, 0.9025304811287438, 0.4306259753353465]
      id: Can1
    - id: Cube
      primitive_poses:
        - position: [-0.9502497380528665, 0.376261986157615, 1.28580049348316]
          orientation: [0, 0, 0.6102761703572291, 0.7921887375456145]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [-0.9710754124817623, 1.094446727067074, 1.28580049348316]
          orientation: [0, 0, 0.90300112246428, 0.4296381882796855]
      id: Object1
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.4195369910293292, 0.907738240440523]
          position: [-0.5540049390607998, 0.9765224426225603, 1.33580049348316]
    - primitive_poses:
        - position: [-0.7658274528726217, 0.4596861430263122, 1.33580049348316]
          orientation: [0, 0, 0.9184645124307741, 0.3955033999920867]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitive_poses:
        - orientation: [0, 0, 0.9993407058079894, 0.03630638669972015]
          position: [-0.2754948550640428, 0.6430501491650457, 1.33580049348316]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitive_poses:
        - orientation: [-0, -0, -0.9822330397396628, 0.1876652755407401]
          position: [-0.9452572483395834, 0.6474598530512009, 1.33580049348316]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.9025304811287438, 0.4306259753353464]
          position: [-1.697760611241189, 0.6811835035867934, 0.7858004934831594]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-1.131550326381522, -0.0183920200839072, 0.7858004934831594]
          orientation: [0, 0, 0.9025304811287438, 0.4306259753353464]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.9025304811287438, 0.4306259753353464]
          position: [-0.3763401776409773, 1.750691819432831, 0.7858004934831594]
    - primitive_poses:
        - position: [0.1898701072186898, 1.051116295762131, 0.7858004934831594]
          orientation: [0, 0, 0.9025304811287438, 0.4306259753353464]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.9025304811287438, 0.4306259753353464]
          position: [-0.7539452520112497, 0.8661498996744619, 1.135800493483159]
name: ""