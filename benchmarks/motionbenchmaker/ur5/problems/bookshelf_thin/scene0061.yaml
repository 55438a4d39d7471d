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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4294428141442881, 0.903094053451707]
          position: [0.6394827971967024, 0.8552420933616283, 0.4400000000000001]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3987409955886437, 0.6643659388320324, 1.44]
          orientation: [0, 0, 0.4294428141442881, 0.903094053451707]
    - primitive_poses:
        - position: [0.320569518432136, 0.7279748427123185, 0.4400000000000001]
          orientation: [0, 0, 0.4294428141442881, 0.903094053451707]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitive_poses:
        - position: [0.7920739524046381, 0.7310771616286557, 0.6900000000000001]
          orientation: [0, 0, 0.4294428141442881, 0.903094053451707]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8029931538724467, 0.3354219606059284, 0.6900000000000001]
          orientation: [0, 0, 0.4294428141442881, 0.903094053451707]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4808071446354185, 0.9843580407512977, 0.9400000000000001]
          orientation: [0, 0, 0.4294428141442881, 0.903094053451707]
      id: Can5
    - id: Can6
      primitive_poses:
        - position: [0.2594579567341136, 0.7777019247046546, 0.9400000000000001]
          orientation: [0, 0, 0.4294428141442881, 0.903094053451707]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.8602866655097452, 0.6755718025239622, 1.19]
          orientation: [0, 0, 0.4294428141442881, 0.903094053451707]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.562941273842108, 0.530754548892072, 1.19]
          orientation: [0, 0, 0.4294428141442881, 0.903094053451707]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6284059393120391, 0.8642554421444647, 1.44]
          orientation: [0, 0, 0.4294428141442881, 0.903094053451707]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.21790048951169, 0.6424246572548169, 0.82]
          orientation: [0, 0, 0.429442814144288, 0.903094053451707]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.429442814144288, 0.903094053451707]
          position: [0.4422459860091437, 1.273582396014486, 0.82]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8392058462558881, 0.1770319551532893, 0.82]
          orientation: [0, 0, 0.429442814144288, 0.903094053451707]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.06355134275334194, 0.8081896939129585, 0.82]
          orientation: [0, 0, 0.429442814144288, 0.903094053451707]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6407259161325157, 0.7253071755838878, 0.35]
          orientation: [0, 0, 0.429442814144288, 0.903094053451707]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6407259161325157, 0.7253071755838878, 0.85]
          orientation: [0, 0, 0.429442814144288, 0.903094053451707]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6407259161325157, 0.7253071755838878, 0.6]
          orientation: [0, 0, 0.429442814144288, 0.903094053451707]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6407259161325157, 0.7253071755838878, 1.1]
          orientation: [0, 0, 0.429442814144288, 0.903094053451707]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6407259161325157, 0.7253071755838878, 1.35]
          orientation: [0, 0, 0.429442814144288, 0.903094053451707]
    - primitive_poses:
        - position: [0.6407259161325157, 0.7253071755838878, 1.6]
          orientation: [0, 0, 0.429442814144288, 0.903094053451707]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.429442814144288, 0.903094053451707]
          position: [0.6407259161325157, 0.7253071755838878, 0.9]
name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]