world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.3320876804616021, 0.9432485210619909]
          position: [0.7745713353304342, 0.74640837707898, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.8398052987180106, 0.3460050153466733, 1.38]
          orientation: [0, 0, 0.3320876804616021, 0.9432485210619909]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6305577178156424, 0.2870967424888378, 1.38]
          orientation: [0, 0, 0.3320876804616021, 0.9432485210619909]
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3320876804616021, 0.9432485210619909]
          position: [0.7398742775362802, 0.7895765793919954, 0.7799999999999999]
      id: Can4
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5182280947067026, 0.7460939763292083, 0.7799999999999999]
          orientation: [0, 0, 0.3320876804616021, 0.9432485210619909]
    - primitive_poses:
        - position: [0.4086038792864459, 0.5632397014285171, 0.7799999999999999]
          orientation: [0, 0, 0.3320876804616021, 0.9432485210619909]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitive_poses:
        - orientation: [0, 0, 0.3320876804616021, 0.9432485210619909]
          position: [1.170139729809494, 0.2542635795917444, 1.08]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.3320876804616021, 0.9432485210619909]
          position: [0.733880823212874, 0.477790517611255, 1.08]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3320876804616021, 0.9432485210619909]
          position: [0.5487067637923451, 0.3889312716224971, 1.08]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.332087680461602, 0.9432485210619909]
          position: [1.00024080870151, 0.6252640229844897, 0.6999999999999998]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.00024080870151, 0.6252640229844897, 1]
          orientation: [0, 0, 0.332087680461602, 0.9432485210619909]
    - primitive_poses:
        - orientation: [0, 0, 0.332087680461602, 0.9432485210619909]
          position: [1.00024080870151, 0.6252640229844897, 1.3]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.332087680461602, 0.9432485210619909]
          position: [1.00024080870151, 0.6252640229844897, 1.6]
    - primitive_poses:
        - orientation: [0, 0, 0.332087680461602, 0.9432485210619909]
          position: [1.313482022159823, 0.2355462504988566, 0.82]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.332087680461602, 0.9432485210619909]
          position: [0.6869995952431974, 1.014981795470123, 0.82]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: ur5_robotiq85
name: ""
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