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
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.3743731772144099, 1.16469373620751, 0.4400000000000001]
          orientation: [0, 0, 0.4222077932180485, 0.9064990785135669]
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4222077932180485, 0.9064990785135669]
          position: [0.1778685392628678, 0.9379640239613669, 1.44]
      id: Can10
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.3946984108077545, 0.7556872474333576, 0.4400000000000001]
          orientation: [0, 0, 0.4222077932180485, 0.9064990785135669]
      id: Can2
    - primitive_poses:
        - position: [0.8313737490834063, 0.7805188505322518, 0.6900000000000001]
          orientation: [0, 0, 0.4222077932180485, 0.9064990785135669]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4222077932180485, 0.9064990785135669]
          position: [0.5494941885070874, 0.6255590728504576, 0.6900000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.4222077932180485, 0.9064990785135669]
          position: [0.5504211302408633, 1.016700043440997, 0.9400000000000001]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.4222077932180485, 0.9064990785135669]
          position: [0.422880670953571, 0.7319959935574367, 0.9400000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.4222077932180485, 0.9064990785135669]
          position: [1.002735787669513, 0.6364643446184866, 1.19]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7621663967445718, 0.4467774119177421, 1.19]
          orientation: [0, 0, 0.4222077932180485, 0.9064990785135669]
      id: Can8
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
      primitive_poses:
        - orientation: [0, 0, 0.4222077932180485, 0.9064990785135669]
          position: [0.4655282223533521, 1.088064775106308, 1.44]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.173938559507658, 0.7538238579039145, 0.82]
          orientation: [0, 0, 0.4222077932180483, 0.9064990785135668]
      id: leg_bl
    - primitive_poses:
        - orientation: [0, 0, 0.4222077932180483, 0.9064990785135668]
          position: [0.4084766085208436, 1.397305016595806, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_br
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
      primitive_poses:
        - orientation: [0, 0, 0.4222077932180483, 0.9064990785135668]
          position: [0.7878498642925231, 0.2945466873118255, 0.82]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.4222077932180483, 0.9064990785135668]
          position: [0.02238791330570837, 0.9380278460037172, 0.82]
    - primitive_poses:
        - orientation: [0, 0, 0.4222077932180483, 0.9064990785135668]
          position: [0.5981632364066832, 0.845925851953816, 0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5981632364066832, 0.845925851953816, 0.85]
          orientation: [0, 0, 0.4222077932180483, 0.9064990785135668]
      id: shelf_middle
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5981632364066832, 0.845925851953816, 0.6]
          orientation: [0, 0, 0.4222077932180483, 0.9064990785135668]
      id: shelf_middle_bottom
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4222077932180483, 0.9064990785135668]
          position: [0.5981632364066832, 0.845925851953816, 1.1]
      id: shelf_middle_top
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top
      primitive_poses:
        - position: [0.5981632364066832, 0.845925851953816, 1.35]
          orientation: [0, 0, 0.4222077932180483, 0.9064990785135668]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5981632364066832, 0.845925851953816, 1.6]
          orientation: [0, 0, 0.4222077932180483, 0.9064990785135668]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.5981632364066832, 0.845925851953816, 0.9]
          orientation: [0, 0, 0.4222077932180483, 0.9064990785135668]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85
name: ""