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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.594636674221343, 0.874509887764466, 1.38]
          orientation: [0, 0, 0.9653782639200373, 0.2608539966163738]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.9653782639200373, 0.2608539966163738]
          position: [-0.5293026079666574, 0.5894736758048531, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, 0.9653782639200373, 0.2608539966163738]
          position: [-0.282707983399998, 0.6153562768678447, 1.38]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.776199897868576, 0.5630719085886829, 0.7799999999999999]
          orientation: [0, 0, 0.9653782639200373, 0.2608539966163738]
      id: Can4
    - primitive_poses:
        - position: [-0.7611091132772749, 0.1918526811809266, 0.7799999999999999]
          orientation: [0, 0, 0.9653782639200373, 0.2608539966163738]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.9653782639200373, 0.2608539966163738]
          position: [-0.3466055375964112, 0.5057518935932296, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
    - primitive_poses:
        - position: [-0.9456775483182915, 0.27236448496378, 1.08]
          orientation: [0, 0, 0.9653782639200373, 0.2608539966163738]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9653782639200373, 0.2608539966163738]
          position: [-0.5758064216499582, 0.5097050229545705, 1.08]
      id: Can8
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9653782639200373, 0.2608539966163738]
          position: [-0.6048463816083588, 0.0627877019241459, 1.08]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9653782639200372, 0.2608539966163737]
          position: [-0.8834144876534068, 0.577717530639643, 0.6999999999999998]
    - primitive_poses:
        - orientation: [0, 0, 0.9653782639200372, 0.2608539966163737]
          position: [-0.8834144876534068, 0.577717530639643, 1]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9653782639200372, 0.2608539966163737]
          position: [-0.8834144876534068, 0.577717530639643, 1.3]
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.8834144876534068, 0.577717530639643, 1.6]
          orientation: [0, 0, 0.9653782639200372, 0.2608539966163737]
    - primitive_poses:
        - position: [-0.6315917092632888, 1.009672723088908, 0.82]
          orientation: [0, 0, 0.9653782639200372, 0.2608539966163737]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitive_poses:
        - position: [-1.135237266043525, 0.1457623381903781, 0.82]
          orientation: [0, 0, 0.9653782639200372, 0.2608539966163737]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: ur5_robotiq85
name: ""