robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.7037543961727445, 0.9212481953222059, 0.4400000000000001]
          orientation: [0, 0, 0.8194280854858562, 0.5731820066235375]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.8194280854858562, 0.5731820066235375]
          position: [-0.7323486612103357, 0.5914441417099907, 1.44]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [-0.5231190540632772, 0.6678257171994991, 0.4400000000000001]
          orientation: [0, 0, 0.8194280854858562, 0.5731820066235375]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.01972640431674424, 1.170960157263441, 0.6900000000000001]
          orientation: [0, 0, 0.8194280854858562, 0.5731820066235375]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.8194280854858562, 0.5731820066235375]
          position: [-0.005616595339829042, 0.8567456968140907, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.7292208032656468, 0.9119514025674124, 0.9400000000000001]
          orientation: [0, 0, 0.8194280854858562, 0.5731820066235375]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8194280854858562, 0.5731820066235375]
          position: [-0.4437936149822725, 0.6967843435431673, 0.9400000000000001]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8194280854858562, 0.5731820066235375]
          position: [-0.2299326755006038, 1.094222039796571, 1.19]
    - primitive_poses:
        - position: [-0.2420773463618809, 0.7704230919458313, 1.19]
          orientation: [0, 0, 0.8194280854858562, 0.5731820066235375]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.7653535792198937, 0.8987607342302348, 1.44]
          orientation: [0, 0, 0.8194280854858562, 0.5731820066235375]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.02189014061175253, 1.383080529347396, 0.82]
          orientation: [0, 0, 0.819428085485856, 0.5731820066235375]
    - primitive_poses:
        - orientation: [0, 0, 0.819428085485856, 0.5731820066235375]
          position: [-0.9612530092566856, 1.040155754781366, 0.82]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.1838647241278656, 0.8194628081604359, 0.82]
          orientation: [0, 0, 0.819428085485856, 0.5731820066235375]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.7554981445170673, 0.4765380335944056, 0.82]
          orientation: [0, 0, 0.819428085485856, 0.5731820066235375]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.819428085485856, 0.5731820066235375]
          position: [-0.38869414256441, 0.9298092814709007, 0.35]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.819428085485856, 0.5731820066235375]
          position: [-0.38869414256441, 0.9298092814709007, 0.85]
    - primitive_poses:
        - position: [-0.38869414256441, 0.9298092814709007, 0.6]
          orientation: [0, 0, 0.819428085485856, 0.5731820066235375]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.819428085485856, 0.5731820066235375]
          position: [-0.38869414256441, 0.9298092814709007, 1.1]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.38869414256441, 0.9298092814709007, 1.35]
          orientation: [0, 0, 0.819428085485856, 0.5731820066235375]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.38869414256441, 0.9298092814709007, 1.6]
          orientation: [0, 0, 0.819428085485856, 0.5731820066235375]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.819428085485856, 0.5731820066235375]
          position: [-0.38869414256441, 0.9298092814709007, 0.9]
robot_model_name: ur5_robotiq85