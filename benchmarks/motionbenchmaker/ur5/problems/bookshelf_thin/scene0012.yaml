world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5637898763657292, 0.8259182618803849]
          position: [0.3180277667140795, 1.046030779762753, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: Can10
      primitive_poses:
        - position: [0.2540467335688569, 0.7489232752705905, 1.44]
          orientation: [0, 0, 0.5637898763657292, 0.8259182618803849]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.1754505604761169, 0.7796668749221335, 0.4400000000000001]
          orientation: [0, 0, 0.5637898763657292, 0.8259182618803849]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, 0.5637898763657292, 0.8259182618803849]
          position: [0.7894718025125663, 0.8616212070779069, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [0.6007818579698918, 0.6132947143591687, 0.6900000000000001]
          orientation: [0, 0, 0.5637898763657292, 0.8259182618803849]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.5637898763657292, 0.8259182618803849]
          position: [0.2804288347767261, 1.060737939988527, 0.9400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.5637898763657292, 0.8259182618803849]
          position: [0.004223887367307014, 0.8466437273639366, 0.9400000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.5637898763657292, 0.8259182618803849]
          position: [0.872351740624202, 0.8292019742299893, 1.19]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.75280217177645, 0.5538306020154793, 1.19]
          orientation: [0, 0, 0.5637898763657292, 0.8259182618803849]
    - id: Can9
      primitive_poses:
        - position: [0.07832839438131928, 1.139791344046578, 1.44]
          orientation: [0, 0, 0.5637898763657292, 0.8259182618803849]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_bl
      primitive_poses:
        - position: [1.008121397382041, 0.9908506263236415, 0.82]
          orientation: [0, 0, 0.5637898763657291, 0.8259182618803849]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.07683268787456105, 1.355132576938673, 0.82]
          orientation: [0, 0, 0.5637898763657291, 0.8259182618803849]
      id: leg_br
    - id: leg_fl
      primitive_poses:
        - orientation: [0, 0, 0.5637898763657291, 0.8259182618803849]
          position: [0.789552227013022, 0.4320774006191533, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
      primitive_poses:
        - position: [-0.1417364824944581, 0.7963593512341851, 0.82]
          orientation: [0, 0, 0.5637898763657291, 0.8259182618803849]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_bottom
      primitive_poses:
        - position: [0.4331924574437915, 0.8936049887789133, 0.35]
          orientation: [0, 0, 0.5637898763657291, 0.8259182618803849]
    - primitive_poses:
        - position: [0.4331924574437915, 0.8936049887789133, 0.85]
          orientation: [0, 0, 0.5637898763657291, 0.8259182618803849]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5637898763657291, 0.8259182618803849]
          position: [0.4331924574437915, 0.8936049887789133, 0.6]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4331924574437915, 0.8936049887789133, 1.1]
          orientation: [0, 0, 0.5637898763657291, 0.8259182618803849]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4331924574437915, 0.8936049887789133, 1.35]
          orientation: [0, 0, 0.5637898763657291, 0.8259182618803849]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4331924574437915, 0.8936049887789133, 1.6]
          orientation: [0, 0, 0.5637898763657291, 0.8259182618803849]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.4331924574437915, 0.8936049887789133, 0.9]
          orientation: [0, 0, 0.5637898763657291, 0.8259182618803849]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]