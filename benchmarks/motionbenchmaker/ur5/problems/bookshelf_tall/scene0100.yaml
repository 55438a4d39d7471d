world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8936838692955669, 0.7019783408109247, 1.38]
          orientation: [0, 0, 0.5755419845634181, 0.817772232351284]
      id: Can1
    - primitive_poses:
        - position: [0.4771122304695263, 0.638869513779601, 1.38]
          orientation: [0, 0, 0.5755419845634181, 0.817772232351284]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - id: Can3
      primitive_poses:
        - position: [0.3434922865668752, 0.4743110780640281, 1.38]
          orientation: [0, 0, 0.5755419845634181, 0.817772232351284]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.4952632925536621, 0.8448282064502273, 0.7799999999999999]
          orientation: [0, 0, 0.5755419845634181, 0.817772232351284]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - id: Can5
      primitive_poses:
        - position: [0.05856411364275976, 0.7889359153224563, 0.7799999999999999]
          orientation: [0, 0, 0.5755419845634181, 0.817772232351284]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.01593894078135671, 0.603181687491727, 0.7799999999999999]
          orientation: [0, 0, 0.5755419845634181, 0.817772232351284]
      id: Can6
    - primitive_poses:
        - position: [0.2582092952701718, 0.929821637106151, 1.08]
          orientation: [0, 0, 0.5755419845634181, 0.817772232351284]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
    - primitive_poses:
        - orientation: [0, 0, 0.5755419845634181, 0.817772232351284]
          position: [0.8436072473698989, 0.5074662505500346, 1.08]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
    - primitive_poses:
        - position: [0.233430800191834, 0.5137725653930859, 1.08]
          orientation: [0, 0, 0.5755419845634181, 0.817772232351284]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5533286830623045, 0.930242709875778, 0.6999999999999998]
          orientation: [0, 0, 0.5755419845634179, 0.817772232351284]
    - primitive_poses:
        - position: [0.5533286830623045, 0.930242709875778, 1]
          orientation: [0, 0, 0.5755419845634179, 0.817772232351284]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.5755419845634179, 0.817772232351284]
          position: [0.5533286830623045, 0.930242709875778, 1.3]
    - id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.5755419845634179, 0.817772232351284]
          position: [0.5533286830623045, 0.930242709875778, 1.6]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.5755419845634179, 0.817772232351284]
          position: [1.023990936590619, 0.7614912858709755, 0.82]
    - primitive_poses:
        - position: [0.08266642953398992, 1.098994133880581, 0.82]
          orientation: [0, 0, 0.5755419845634179, 0.817772232351284]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_model_name: ur5_robotiq85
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
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world