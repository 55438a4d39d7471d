world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.9750926735791318, 0.2217978312164051]
          position: [-0.8208653425781856, 0.4823534344133255, 1.261273569911666]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - id: Cube
      primitive_poses:
        - position: [-0.8307740041505107, 0.06765905707678643, 1.311273569911666]
          orientation: [-0, -0, -0.936371236146357, 0.3510112649442231]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.9893848047464534, 0.1453193316005218]
          position: [-1.267734135181539, 0.5771760919516142, 1.311273569911666]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [-0.8894819743022421, 0.7826541190836915, 1.361273569911666]
          orientation: [0, 0, 0.99722722938613, 0.07441675195050601]
    - primitive_poses:
        - position: [-0.7572685072841771, 0.2025190984722098, 1.361273569911666]
          orientation: [0, 0, 0.8660051742996597, 0.500035036858635]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitive_poses:
        - position: [-0.5589710089722402, 0.6033362991153085, 1.361273569911666]
          orientation: [0, 0, 0.7147090640807915, 0.6994218710626364]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6691532808310617, 0.7431244086645429]
          position: [-1.053408004988537, 0.3191275317813873, 1.361273569911666]
    - primitive_poses:
        - orientation: [0, 0, 0.9750926735791317, 0.221797831216405]
          position: [-1.776717141531356, -0.05344238119448239, 0.8112735699116658]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.9652668418094978, -0.4427345736172257, 0.8112735699116658]
          orientation: [0, 0, 0.9750926735791317, 0.221797831216405]
    - primitive_poses:
        - position: [-1.041387444732841, 1.479297073835695, 0.8112735699116658]
          orientation: [0, 0, 0.9750926735791317, 0.221797831216405]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.2299371450109826, 1.090004881412951, 0.8112735699116658]
          orientation: [0, 0, 0.9750926735791317, 0.221797831216405]
    - primitive_poses:
        - position: [-1.003327143271169, 0.5182812501092344, 1.161273569911666]
          orientation: [0, 0, 0.9750926735791317, 0.221797831216405]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: ur5_robotiq85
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