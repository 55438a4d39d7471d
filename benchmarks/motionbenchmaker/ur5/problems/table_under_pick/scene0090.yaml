name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.6566697563440037, 0.3876777798826498, 1.345840111475314]
          orientation: [0, 0, 0.2982682351010013, 0.9544820898946895]
      id: Can1
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4625627859478339, 0.8865865265478484]
          position: [0.2415583925710892, 0.6316964457600774, 1.395840111475314]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1564762127874333, 0.9876817274971235]
          position: [1.050224546786054, 0.66730574284669, 1.395840111475314]
      id: Object1
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.1513926461358986, 0.9884737056168823]
          position: [1.01740838020396, 0.3421100608395156, 1.445840111475314]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.696068949413819, 0.7179749422242693]
          position: [0.3607078407825791, 0.481030278032592, 1.445840111475314]
      id: Object3
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.7238498138016656, 0.6899575690281935]
          position: [0.5879115333284363, 0.03808864094988695, 1.445840111475314]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.278221521788364, 0.9605169362451488]
          position: [0.7433455553459664, 0.6180483991979113, 1.445840111475314]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.2982682351010012, 0.9544820898946894]
          position: [0.6751862204524103, 1.459749575690594, 0.8958401114753136]
    - primitive_poses:
        - position: [-0.06467868742111067, 0.9473045365914663, 0.8958401114753136]
          orientation: [0, 0, 0.2982682351010012, 0.9544820898946894]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.643137960972985, 0.06222697192949871, 0.8958401114753136]
          orientation: [0, 0, 0.2982682351010012, 0.9544820898946894]
    - primitive_poses:
        - position: [0.9032730530994635, -0.4502180671696291, 0.8958401114753136]
          orientation: [0, 0, 0.2982682351010012, 0.9544820898946894]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.7892296367759368, 0.5047657542604823, 1.245840111475313]
          orientation: [0, 0, 0.2982682351010012, 0.9544820898946894]
      id: table_top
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]