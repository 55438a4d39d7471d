fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - position: [-0.7726149666920579, 0.3575953096759087, 1.243389286382865]
          orientation: [0, 0, 0.9821114612135438, 0.1883004985468653]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [-0.721402258037835, -0.09657531656693819, 1.293389286382865]
          orientation: [-0, -0, -0.9637211439978541, 0.2669111399163914]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.9323149678714504, 0.3616473429777364]
          position: [-1.13689486447979, 0.5102915889524571, 1.293389286382865]
      id: Object1
    - primitive_poses:
        - position: [-0.7662808299155324, 0.6178916938120627, 1.343389286382865]
          orientation: [0, 0, 0.6753447902229037, 0.7375021452977489]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6527094335461825, 0.7576083390247376]
          position: [-0.6286501841611013, 0.02488514833711852, 1.343389286382865]
      id: Object3
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.7991779619805538, 0.6010944893147903]
          position: [-0.5407013046222475, 0.5020851037846966, 1.343389286382865]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - position: [-0.9732021810477577, 0.2888848865896519, 1.343389286382865]
          orientation: [0, 0, 0.818567169025381, 0.5744108197046549]
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.9821114612135438, 0.1883004985468653]
          position: [-1.646545957648071, -0.173864988260658, 0.7933892863828647]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.9821114612135438, 0.1883004985468653]
          position: [-0.8103686976034675, -0.5067427282558392, 0.7933892863828647]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.9821114612135438, 0.1883004985468653]
          position: [-1.017776893212729, 1.405580947379149, 0.7933892863828647]
      id: table_leg_right_back
    - primitive_poses:
        - position: [-0.1815996331681252, 1.072703207383967, 0.7933892863828647]
          orientation: [0, 0, 0.9821114612135438, 0.1883004985468653]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9821114612135438, 0.1883004985468653]
          position: [-0.914072795408098, 0.4494191095616548, 1.143389286382865]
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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85