name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
world:
  collision_objects:
    - id: Can1
      pose:
        position: [-0.02983208472304042, -0.02089051834793827, 0.1089949853685016]
        orientation: [0, 0, 0.8814479538020878, 0.4722811712720641]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.85, 0, 0.8]
          orientation: [0, 0, 0, 1]
    - id: Cube
      pose:
        position: [0.08252610572227427, 0.1547089148612379, 0.1089949853685016]
        orientation: [0, 0, 0.915724721446756, 0.4018062151476271]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.75, 0.4, 0.85]
          orientation: [0, 0, 0, 1]
    - id: Object1
      pose:
        position: [-0.2749202386995841, -0.09725523969064419, 0.1089949853685016]
        orientation: [0, 0, 0.8118408172789103, 0.5838788293815006]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.35, 0, 0.85]
          orientation: [0, 0, 0, 1]
    - id: Object2
      pose:
        position: [-1.209605376484688, 0.3311221435406256, 0.1089949853685016]
        orientation: [0, 0, 0.4641725064915322, 0.8857448189051792]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.05, -0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object3
      pose:
        position: [0.06045764874888968, 0.6761330988427301, 0.1089949853685016]
        orientation: [0, 0, 0.9998791292065249, 0.0155475714245541]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.65, 0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object4
      pose:
        position: [0.1231285006588711, 0.07358357072091526, 0.1089949853685016]
        orientation: [0, 0, 0.9322986200825241, 0.3616894842157033]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.65, -0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object5
      pose:
        position: [0.2638493091214572, 0.4744530595512059, 0.1089949853685016]
        orientation: [0, 0, 0.9692260608343854, 0.2461723847214799]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.05, 0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: table_leg_left_back
      pose:
        position: [-0.03481791432340273, 0.01101194989838021, 0.1089949853685016]
        orientation: [0, 0, 0.8814479538020877, 0.472281171272064]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.5, 0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_left_front
      pose:
        position: [-0.03481791432340273, 0.01101194989838021, 0.1089949853685016]
        orientation: [0, 0, 0.8814479538020877, 0.472281171272064]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6, 0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_right_back
      pose:
        position: [-0.03481791432340273, 0.01101194989838021, 0.1089949853685016]
        orientation: [0, 0, 0.8814479538020877, 0.472281171272064]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.5, -0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_right_front
      pose:
        position: [-0.03481791432340273, 0.01101194989838021, 0.1089949853685016]
        orientation: [0, 0, 0.8814479538020877, 0.472281171272064]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6, -0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_top
      pose:
        position: [-0.03481791432340273, 0.01101194989838021, 0.1089949853685016]
        orientation: [0, 0, 0.8814479538020877, 0.472281171272064]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.05, 0, 0.7]
          orientation: [0, 0, 0, 1]