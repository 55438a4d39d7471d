robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
          position: [-0.5722862076502723, 0.8081786334402216, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [-0.4915205332532788, 0.5974674648491343, 1.38]
          orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
          position: [-0.6228203593196019, 0.1465440587298889, 1.38]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.6783241024979693, 0.688066687232607, 0.7799999999999999]
          orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.3503947511043022, 0.7573243950374609, 0.7799999999999999]
          orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
      id: Can5
    - id: Can6
      primitive_poses:
        - position: [-0.4506034362351381, 0.3416187518975765, 0.7799999999999999]
          orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
          position: [-0.8259555370162647, 0.5208406314260153, 1.08]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.3446892391020101, 0.7637871803623724, 1.08]
          orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
          position: [-0.3587689054809087, 0.4456421695049952, 1.08]
    - id: shelf_bottom
      primitive_poses:
        - position: [-0.7692793961705824, 0.7361375038483458, 0.6999999999999998]
          orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.7692793961705824, 0.7361375038483458, 1]
          orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.7692793961705824, 0.7361375038483458, 1.3]
          orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.7692793961705824, 0.7361375038483458, 1.6]
          orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-0.438368986596352, 1.110968533560955, 0.82]
          orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
    - primitive_poses:
        - position: [-1.100189805744813, 0.3613064741357362, 0.82]
          orientation: [0, 0, 0.9353240239150331, 0.3537922699655697]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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