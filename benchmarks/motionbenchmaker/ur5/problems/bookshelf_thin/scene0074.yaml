world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [1.112332773392586, 0.4150373264618705, 0.4400000000000001]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
      primitive_poses:
        - position: [0.812327066590661, 0.4310780507630551, 1.44]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - primitive_poses:
        - orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
          position: [0.8123469391283978, 0.3750349455413855, 0.4400000000000001]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
          position: [1.112561305672296, -0.229453013317933, 0.6900000000000001]
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - position: [0.8126180152867014, -0.3894345884486403, 0.6900000000000001]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.112386160684747, 0.2644783152439019, 0.9400000000000001]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8124249033335545, 0.1551658874988689, 0.9400000000000001]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.112551777811257, -0.2025832231661234, 1.19]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8124864885041617, -0.01851219237912843, 1.19]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.112334890317245, 0.4090673274112608, 1.44]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.312641960580962, -0.4568747409826579, 0.82]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.312287366801605, 0.543125196148966, 0.82]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7126419983019883, -0.4570874972502726, 0.82]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7122874045226302, 0.5429124398813512, 0.82]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.012464682551796, 0.04301884944934668, 0.35]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.012464682551796, 0.04301884944934668, 0.85]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.012464682551796, 0.04301884944934668, 0.6]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.012464682551796, 0.04301884944934668, 1.1]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.012464682551796, 0.04301884944934668, 1.35]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.012464682551796, 0.04301884944934668, 1.6]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [1.012464682551796, 0.04301884944934668, 0.9]
          orientation: [0, 0, 0.0001772968924655456, 0.9999999842829058]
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
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: ur5_robotiq85