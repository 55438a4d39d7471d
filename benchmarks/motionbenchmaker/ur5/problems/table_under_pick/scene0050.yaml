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
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.9061150890865085, 0.4230312581000946]
          position: [-0.6186132485643185, 0.615390369070011, 1.334801719400727]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [-0, -0, -0.9574323540868078, 0.2886577339130091]
          position: [-0.9479527311243525, 0.2840728725077794, 1.384801719400727]
    - primitive_poses:
        - position: [-0.9803723690061434, 0.9465135360624903, 1.384801719400727]
          orientation: [0, 0, 0.925994446599408, 0.3775371304481938]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitive_poses:
        - orientation: [-0, -0, -0.948786315095886, 0.3159185469179837]
          position: [-0.6726239286845556, 0.9158998260383134, 1.434801719400727]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [-0.6185625492388545, 0.4033022682655725, 1.434801719400727]
          orientation: [-0, -0, -0.9414069513145822, 0.3372728154129592]
      id: Object3
    - id: Object4
      primitive_poses:
        - position: [-0.4183737787787249, 0.6342958908984541, 1.434801719400727]
          orientation: [0, 0, 0.5996915357543865, 0.80023125529096]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.9872628909606338, 0.1590974045421606]
          position: [-0.9626944706147703, 0.65134002654169, 1.434801719400727]
      id: Object5
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.9061150890865085, 0.4230312581000946]
          position: [-1.682805321131145, 0.6142707870732138, 0.8848017194007272]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-1.104925122724693, -0.07569622394232731, 0.8848017194007272]
          orientation: [0, 0, 0.9061150890865085, 0.4230312581000946]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.9061150890865085, 0.4230312581000946]
          position: [-0.3795343003240118, 1.705822272952068, 0.8848017194007272]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9061150890865085, 0.4230312581000946]
          position: [0.1983458980824403, 1.015855261936526, 0.8848017194007272]
    - id: table_top
      primitive_poses:
        - position: [-0.7422297115243521, 0.8150630245048701, 1.234801719400727]
          orientation: [0, 0, 0.9061150890865085, 0.4230312581000946]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]