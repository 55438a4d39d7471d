fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
          position: [1.084650945638771, -0.2879284693502746, 1.38]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
          position: [0.8821972144539523, -0.2517292199067485, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [0.6657838688562311, 0.02359612950352324, 1.38]
          orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
    - primitive_poses:
        - orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
          position: [1.085584464365253, -0.3039195050412931, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8493502020820564, 0.3109351726563605, 0.7799999999999999]
          orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6873518270046585, -0.3458597568648413, 0.7799999999999999]
          orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
      id: Can6
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.050659572873857, 0.2943386450104973, 1.08]
          orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
      id: Can7
    - id: Can8
      primitive_poses:
        - position: [0.8864450809125163, -0.3244945348625196, 1.08]
          orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6659258519327701, 0.0211639807098811, 1.08]
          orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
      id: Can9
    - id: shelf_bottom
      primitive_poses:
        - position: [1.173841525773164, -0.09984833046754703, 0.6999999999999998]
          orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitive_poses:
        - orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
          position: [1.173841525773164, -0.09984833046754703, 1]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
          position: [1.173841525773164, -0.09984833046754703, 1.3]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.173841525773164, -0.09984833046754703, 1.6]
          orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
      id: shelf_top
    - id: side_left
      primitive_poses:
        - position: [1.202980729367006, -0.5989985150952968, 0.82]
          orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [1.144702322179322, 0.3993018541602027, 0.82]
          orientation: [0, 0, 0.02915159296248294, 0.9995750020022258]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_right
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
name: ""