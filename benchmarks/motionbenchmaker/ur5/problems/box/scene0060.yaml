world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.6224461525532911, 0.5982174190379338, 0.389340174780282]
          orientation: [0, 0, 0.8561210408607008, 0.5167753509945988]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
      primitive_poses:
        - orientation: [0, 0, 0.8561210408607006, 0.5167753509945988]
          position: [-0.4612387761055465, 0.6830959890391395, 0.2793401747802822]
    - primitive_poses:
        - orientation: [0, 0, 0.8561210408607006, 0.5167753509945988]
          position: [-0.6242990417286328, 0.9927915650083942, 0.639340174780282]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [-0.3278181497880731, 0.197878957920269, 0.7908719853895028, 0.4773894441731815]
          position: [-0.5078274234264284, 0.7715804393160696, 1.189340174780282]
    - primitive_poses:
        - position: [-0.2981785104824601, 0.3734004130698847, 0.539340174780282]
          orientation: [0, 0, 0.8561210408607006, 0.5167753509945988]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      id: side_front
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.8561210408607006, 0.5167753509945988]
          position: [-0.1515432001362917, 0.846156254662226, 0.639340174780282]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [-0.7709343520748014, 0.5200357234160531, 0.639340174780282]
          orientation: [0, 0, 0.8561210408607006, 0.5167753509945988]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: ur5_robotiq85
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