robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.2040732816581017, 0.9789556147820458]
          position: [0.9515317693496368, 0.3969737619249651, 1.38]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.2040732816581017, 0.9789556147820458]
          position: [0.8096227602455747, 0.2220030213029058, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.2040732816581017, 0.9789556147820458]
          position: [0.6662309574863916, 0.05043426796112905, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9160370739334363, 0.4784095718951347, 0.7799999999999999]
          orientation: [0, 0, 0.2040732816581017, 0.9789556147820458]
    - id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.2040732816581017, 0.9789556147820458]
          position: [0.7848505410729881, 0.278838154255121, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.2040732816581017, 0.9789556147820458]
          position: [0.821089744701978, -0.3048596885026709, 0.7799999999999999]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - position: [1.13278769201012, -0.01888338801439451, 1.08]
          orientation: [0, 0, 0.2040732816581017, 0.9789556147820458]
    - primitive_poses:
        - position: [0.9321244049271846, -0.05905364196322099, 1.08]
          orientation: [0, 0, 0.2040732816581017, 0.9789556147820458]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2040732816581017, 0.9789556147820458]
          position: [0.5154676059843885, 0.3963320281593826, 1.08]
      id: Can9
    - primitive_poses:
        - position: [1.124216902720317, 0.2510576039377651, 0.6999999999999998]
          orientation: [0, 0, 0.2040732816581017, 0.9789556147820457]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.2040732816581017, 0.9789556147820457]
          position: [1.124216902720317, 0.2510576039377651, 1]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.124216902720317, 0.2510576039377651, 1.3]
          orientation: [0, 0, 0.2040732816581017, 0.9789556147820457]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.2040732816581017, 0.9789556147820457]
          position: [1.124216902720317, 0.2510576039377651, 1.6]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.323995587626513, -0.2072964917755281, 0.82]
          orientation: [0, 0, 0.2040732816581017, 0.9789556147820457]
    - primitive_poses:
        - position: [0.9244382178141207, 0.7094116996510583, 0.82]
          orientation: [0, 0, 0.2040732816581017, 0.9789556147820457]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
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
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world