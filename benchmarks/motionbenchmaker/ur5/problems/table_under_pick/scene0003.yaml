world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.7700667295831379, 0.6379633469010038]
          position: [-0.08456107982362661, 0.8601138107895682, 1.25694019253774]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - position: [-0.398756222208551, 0.7542750467575037, 1.30694019253774]
          orientation: [0, 0, 0.9677898216838373, 0.2517595301973026]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.7610818439804872, 0.6486558615809015]
          position: [-0.1881248186831165, 1.441656971026575, 1.30694019253774]
    - primitive_poses:
        - position: [0.03894576832126129, 1.111741565344966, 1.35694019253774]
          orientation: [0, 0, 0.2852656270223513, 0.9584484973328222]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [-0.2326151399595474, 0.658176456646252, 1.35694019253774]
          orientation: [0, 0, 0.9999353032416211, 0.01137494312457688]
    - primitive_poses:
        - position: [0.1375447001333145, 0.7661363580382429, 1.35694019253774]
          orientation: [0, 0, 0.5259913300675167, 0.850489929801526]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [-0.3492261285389332, 1.157979852600809, 1.35694019253774]
          orientation: [0, 0, 0.756283399303924, 0.6542441592687713]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-1.041391795938724, 1.385569084593543, 0.8069401925377402]
          orientation: [0, 0, 0.7700667295831379, 0.6379633469010038]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.8739868135191587, 0.5012752579379988, 0.8069401925377402]
          orientation: [0, 0, 0.7700667295831379, 0.6379633469010038]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6289409877439701, 1.701778495830499, 0.8069401925377402]
          orientation: [0, 0, 0.7700667295831379, 0.6379633469010038]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.7963459701635353, 0.8174846691749551, 0.8069401925377402]
          orientation: [0, 0, 0.7700667295831379, 0.6379633469010038]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-0.1225229128875943, 1.101526876884249, 1.15694019253774]
          orientation: [0, 0, 0.7700667295831379, 0.6379633469010038]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""