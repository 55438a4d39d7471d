robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6576613277671727, 0.753313731429024]
          position: [0.06328674126055053, 1.170550553574919, 0.4400000000000001]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitive_poses:
        - position: [-0.01383589814196835, 0.8782852211140847, 1.44]
          orientation: [0, 0, 0.6576613277671727, 0.753313731429024]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.6576613277671727, 0.753313731429024]
          position: [-0.2288620766411524, 0.9075738052233567, 0.4400000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3434549722518081, 1.132389010383263, 0.6900000000000001]
          orientation: [0, 0, 0.6576613277671727, 0.753313731429024]
      id: Can3
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5298036193558191, 0.8042364153152203, 0.6900000000000001]
          orientation: [0, 0, 0.6576613277671727, 0.753313731429024]
      id: Can4
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1179213364101057, 1.195232794877722, 0.9400000000000001]
          orientation: [0, 0, 0.6576613277671727, 0.753313731429024]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6576613277671727, 0.753313731429024]
          position: [0.0008912113776813196, 0.8762792505440671, 0.9400000000000001]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5730141085146104, 1.10112090099578, 1.19]
          orientation: [0, 0, 0.6576613277671727, 0.753313731429024]
    - primitive_poses:
        - position: [0.5420502947233136, 0.8025683031622567, 1.19]
          orientation: [0, 0, 0.6576613277671727, 0.753313731429024]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.08417400093047901, 1.167705512724894, 1.44]
          orientation: [0, 0, 0.6576613277671727, 0.753313731429024]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7090251187539515, 1.284441697873133, 0.82]
          orientation: [0, 0, 0.6576613277671725, 0.753313731429024]
    - primitive_poses:
        - position: [-0.2818254989197589, 1.419404853792172, 0.82]
          orientation: [0, 0, 0.6576613277671725, 0.753313731429024]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.6576613277671725, 0.753313731429024]
          position: [0.6280472252025278, 0.6899313272689065, 0.82]
    - primitive_poses:
        - orientation: [0, 0, 0.6576613277671725, 0.753313731429024]
          position: [-0.3628033924711826, 0.8248944831879457, 0.82]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1731108631413844, 1.054668090530539, 0.35]
          orientation: [0, 0, 0.6576613277671725, 0.753313731429024]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6576613277671725, 0.753313731429024]
          position: [0.1731108631413844, 1.054668090530539, 0.85]
    - primitive_poses:
        - position: [0.1731108631413844, 1.054668090530539, 0.6]
          orientation: [0, 0, 0.6576613277671725, 0.753313731429024]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.1731108631413844, 1.054668090530539, 1.1]
          orientation: [0, 0, 0.6576613277671725, 0.753313731429024]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.1731108631413844, 1.054668090530539, 1.35]
          orientation: [0, 0, 0.6576613277671725, 0.753313731429024]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1731108631413844, 1.054668090530539, 1.6]
          orientation: [0, 0, 0.6576613277671725, 0.753313731429024]
    - primitive_poses:
        - orientation: [0, 0, 0.6576613277671725, 0.753313731429024]
          position: [0.1731108631413844, 1.054668090530539, 0.9]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]