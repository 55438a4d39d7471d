robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4917506643422315, 0.8707360588140208]
          position: [0.4190174610623583, 0.6669552684221306, 1.288696300691767]
    - primitive_poses:
        - position: [0.1027692771087767, 0.7776532325699904, 1.338696300691767]
          orientation: [0, 0, 0.8760360099730781, 0.4822456938433449]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.6764917859191992, 0.736450177258348]
          position: [0.5628577488326378, 1.148704809670085, 1.338696300691767]
    - id: Object2
      primitive_poses:
        - position: [0.7513036421992028, 0.7720711407227221, 1.388696300691767]
          orientation: [0, 0, 0.7198533612673653, 0.6941261688425786]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.9554650511564058, 0.2951042799057426]
          position: [0.09798913994019465, 0.647567091024346, 1.388696300691767]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.470053929124027, 0.3041536680794443, 1.388696300691767]
          orientation: [0, 0, 0.8115663908312378, 0.5842602102429688]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.2866503228151859, 0.8894115811019344, 1.388696300691767]
          orientation: [0, 0, 0.8839921761716694, 0.4675016924753068]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.4917506643422315, 0.8707360588140208]
          position: [0.004011293419896055, 1.677748467018067, 0.8386963006917671]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.4917506643422315, 0.8707360588140208]
          position: [-0.460715017994257, 0.9070154033187111, 0.8386963006917671]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.459840413740902, 0.7999321010135559, 0.8386963006917671]
          orientation: [0, 0, 0.4917506643422315, 0.8707360588140208]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9951141023267489, 0.02919903731419988, 0.8386963006917671]
          orientation: [0, 0, 0.4917506643422315, 0.8707360588140208]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4917506643422315, 0.8707360588140208]
          position: [0.4995626978733224, 0.8534737521661335, 1.188696300691767]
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
name: ""