robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.7872488834547777, 0.6166353829445778]
          position: [-0.1297779648221574, 0.9537238995050699, 1.271265741313476]
    - primitive_poses:
        - orientation: [0, 0, 0.9921171644187662, 0.1253137345452082]
          position: [-0.4649776341793452, 0.6481356998802769, 1.321265741313476]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - id: Object1
      primitive_poses:
        - position: [-0.2555659673699415, 1.484763323085413, 1.321265741313476]
          orientation: [0, 0, 0.1606657472868049, 0.9870088741489474]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1708098209431721, 0.9853040165701963]
          position: [0.05477336264520694, 1.073471772704945, 1.371265741313476]
      id: Object2
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - position: [-0.3142949331235397, 0.6045748129895679, 1.371265741313476]
          orientation: [0, 0, 0.5634856074618541, 0.826125880349566]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.6107179948282679, 0.791848174079438]
          position: [0.1991010916650816, 0.7628038158785189, 1.371265741313476]
    - primitive_poses:
        - position: [-0.3138047863137466, 1.030214868787028, 1.371265741313476]
          orientation: [0, 0, 0.9406235499028021, 0.3394515243274818]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - position: [-1.120617737747822, 1.337805574409028, 0.8212657413134757]
          orientation: [0, 0, 0.7872488834547776, 0.6166353829445778]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.9050482896463925, 0.464003644309738, 0.8212657413134757]
          orientation: [0, 0, 0.7872488834547776, 0.6166353829445778]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.7872488834547776, 0.6166353829445778]
          position: [0.5298970191063938, 1.744992309711728, 0.8212657413134757]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.7872488834547776, 0.6166353829445778]
          position: [0.7454664672078227, 0.8711903796124372, 0.8212657413134757]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.7872488834547776, 0.6166353829445778]
          position: [-0.1875756352699993, 1.104497977010733, 1.171265741313475]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]