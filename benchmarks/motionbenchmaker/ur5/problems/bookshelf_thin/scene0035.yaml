world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.3502076534468313, 1.046626652137216, 0.4400000000000001]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
    - primitive_poses:
        - position: [-0.418818024839326, 0.7394277787150305, 1.44]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.2903255723219571, 0.7507375526603357, 0.4400000000000001]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitive_poses:
        - position: [0.2740644185735621, 1.101574439937932, 0.6900000000000001]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.03892601293538353, 0.7797179396592572, 0.6900000000000001]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - primitive_poses:
        - position: [-0.2144225741835826, 1.058578315612587, 0.9400000000000001]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.1928321278636594, 0.7593188256952128, 0.9400000000000001]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
      id: Can6
    - primitive_poses:
        - orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
          position: [0.1914982582227114, 1.094307051147343, 1.19]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.1824117231744452, 0.7923474047787434, 1.19]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
      primitive_poses:
        - position: [-0.3461595253424081, 1.04698296422299, 1.44]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
    - primitive_poses:
        - orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
          position: [0.4356435060596266, 1.316569704819966, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_bl
    - id: leg_br
      primitive_poses:
        - orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
          position: [-0.5605051876170248, 1.228889718013962, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitive_poses:
        - orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
          position: [0.4882514981432292, 0.7188804886139757, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [-0.5078971955334223, 0.6312005018079714, 0.82]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.03612684473689784, 0.9738851033139689, 0.35]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
      id: shelf_bottom
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.03612684473689784, 0.9738851033139689, 0.85]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.03612684473689784, 0.9738851033139689, 0.6]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.03612684473689784, 0.9738851033139689, 1.1]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.03612684473689784, 0.9738851033139689, 1.35]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.03612684473689784, 0.9738851033139689, 1.6]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.03612684473689784, 0.9738851033139689, 0.9]
          orientation: [0, 0, 0.7374550789051507, 0.675396184914453]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
robot_model_name: ur5_robotiq85