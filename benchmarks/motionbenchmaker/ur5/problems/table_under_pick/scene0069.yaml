name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.2997510746700834, 0.9018864393032138, 1.171075095900405]
          orientation: [0, 0, 0.5938510767983194, 0.8045749800891631]
    - primitive_poses:
        - orientation: [0, 0, 0.9189302481508996, 0.3944200793992699]
          position: [-0.1820503465260072, 0.8291339505848707, 1.221075095900405]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, -0.1470658183309223, 0.9891267083031661]
          position: [0.5564061613696907, 1.386074471433776, 1.221075095900405]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - primitive_poses:
        - orientation: [0, 0, 0.9597396746357112, 0.2808910054276206]
          position: [0.5236943115337657, 1.003634924585907, 1.271075095900405]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - orientation: [0, 0, 0.1833685530073118, 0.9830442379506656]
          position: [0.112686573792924, 0.7755958520025737, 1.271075095900405]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.4762569696577954, 0.5299292968912102, 1.271075095900405]
          orientation: [0, 0, 0.01655430331021328, 0.9998629681320904]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.2163668447001715, 1.143447758742912, 1.271075095900405]
          orientation: [0, 0, 0.6995049050576302, 0.7146277966888192]
    - primitive_poses:
        - position: [-0.3277953521524506, 1.724815246334867, 0.7210750959004052]
          orientation: [0, 0, 0.5938510767983191, 0.8045749800891631]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.5930089696063094, 0.8647793534111829, 0.7210750959004052]
          orientation: [0, 0, 0.5938510767983191, 0.8045749800891631]
    - primitive_poses:
        - position: [1.29671689003673, 1.223856191144245, 0.7210750959004052]
          orientation: [0, 0, 0.5938510767983191, 0.8045749800891631]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.5938510767983191, 0.8045749800891631]
          position: [1.031503272582871, 0.3638202982205608, 0.7210750959004052]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.3518539602152103, 1.044317772277714, 1.071075095900405]
          orientation: [0, 0, 0.5938510767983191, 0.8045749800891631]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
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
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: ur5_robotiq85