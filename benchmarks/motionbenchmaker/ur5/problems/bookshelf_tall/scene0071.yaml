world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.9320668993991269, 0.4731232441505924, 1.38]
          orientation: [0, 0, 0.0794269808292528, 0.9968406867279995]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.7456320982792525, 0.3726035685742176, 1.38]
          orientation: [0, 0, 0.0794269808292528, 0.9968406867279995]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6379294089522565, -0.2188393702636636, 1.38]
          orientation: [0, 0, 0.0794269808292528, 0.9968406867279995]
      id: Can3
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9750735450967851, 0.2049612151252826, 0.7799999999999999]
          orientation: [0, 0, 0.0794269808292528, 0.9968406867279995]
    - primitive_poses:
        - orientation: [0, 0, 0.0794269808292528, 0.9968406867279995]
          position: [0.7935932325259133, 0.07354850707612588, 0.7799999999999999]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.0794269808292528, 0.9968406867279995]
          position: [0.6474643156596983, -0.2782929706957906, 0.7799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.0794269808292528, 0.9968406867279995]
          position: [1.053618367299468, -0.2847942296349824, 1.08]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7720386513436022, 0.2079491358829911, 1.08]
          orientation: [0, 0, 0.0794269808292528, 0.9968406867279995]
    - primitive_poses:
        - orientation: [0, 0, 0.0794269808292528, 0.9968406867279995]
          position: [0.5897066695016445, 0.08184689453236244, 1.08]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.087951920496213, 0.1326277462269079, 0.6999999999999998]
          orientation: [0, 0, 0.0794269808292528, 0.9968406867279994]
      id: shelf_bottom
    - primitive_poses:
        - orientation: [0, 0, 0.0794269808292528, 0.9968406867279994]
          position: [1.087951920496213, 0.1326277462269079, 1]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_bottom
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_top
      primitive_poses:
        - position: [1.087951920496213, 0.1326277462269079, 1.3]
          orientation: [0, 0, 0.0794269808292528, 0.9968406867279994]
    - primitive_poses:
        - position: [1.087951920496213, 0.1326277462269079, 1.6]
          orientation: [0, 0, 0.0794269808292528, 0.9968406867279994]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitive_poses:
        - position: [1.167127966610777, -0.3610636084894416, 0.82]
          orientation: [0, 0, 0.0794269808292528, 0.9968406867279994]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.0794269808292528, 0.9968406867279994]
          position: [1.008775874381649, 0.6263191009432576, 0.82]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: ur5_robotiq85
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