robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3934126542860641, 0.9193619980440751]
          position: [0.7644742049689048, 0.6451396668570556, 1.38]
      id: Can1
    - primitive_poses:
        - position: [0.3437426763699771, 0.7702408190685591, 1.38]
          orientation: [0, 0, 0.3934126542860641, 0.9193619980440751]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - position: [0.4654337194750421, 0.3776076156954589, 1.38]
          orientation: [0, 0, 0.3934126542860641, 0.9193619980440751]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.3934126542860641, 0.9193619980440751]
          position: [0.5943617590583521, 0.8075094909662254, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.6906799280964844, 0.439094322183952, 0.7799999999999999]
          orientation: [0, 0, 0.3934126542860641, 0.9193619980440751]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.3934126542860641, 0.9193619980440751]
          position: [0.177570433589006, 0.6523688822601639, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
    - primitive_poses:
        - orientation: [0, 0, 0.3934126542860641, 0.9193619980440751]
          position: [0.4956524231727214, 0.9017260982220532, 1.08]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3934126542860641, 0.9193619980440751]
          position: [0.7696304563678571, 0.3637372057770236, 1.08]
      id: Can8
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2181563301973875, 0.6136302417195363, 1.08]
          orientation: [0, 0, 0.3934126542860641, 0.9193619980440751]
      id: Can9
    - id: shelf_bottom
      primitive_poses:
        - position: [0.7724362167947922, 0.7757804913702273, 0.6999999999999998]
          orientation: [0, 0, 0.393412654286064, 0.9193619980440751]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_middle_bottom
      primitive_poses:
        - orientation: [0, 0, 0.393412654286064, 0.9193619980440751]
          position: [0.7724362167947922, 0.7757804913702273, 1]
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.393412654286064, 0.9193619980440751]
          position: [0.7724362167947922, 0.7757804913702273, 1.3]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.393412654286064, 0.9193619980440751]
          position: [0.7724362167947922, 0.7757804913702273, 1.6]
      id: shelf_top
    - id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [1.134124860695051, 0.4305540079226334, 0.82]
          orientation: [0, 0, 0.393412654286064, 0.9193619980440751]
    - primitive_poses:
        - orientation: [0, 0, 0.393412654286064, 0.9193619980440751]
          position: [0.4107475728945334, 1.121006974817821, 0.82]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""