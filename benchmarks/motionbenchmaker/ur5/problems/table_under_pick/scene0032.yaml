fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [-0.2290131395051102, 0.7369772224253365, 1.255112050218597]
          orientation: [0, 0, 0.8108435516456295, 0.5852629620561187]
      id: Can1
    - id: Cube
      primitive_poses:
        - position: [-0.5888465061547423, 0.4678813528830789, 1.305112050218597]
          orientation: [0, 0, 0.4435217515487537, 0.8962636084897824]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, 0.5952771449636706, 0.8035204544278267]
          position: [-0.4014280880599442, 1.339785908292546, 1.305112050218597]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [-0.01969592932547448, 0.9582671951717487, 1.355112050218597]
          orientation: [0, 0, 0.9948194663175374, 0.1016574121040381]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [-0.3855429229693148, 0.4620610367155688, 1.355112050218597]
          orientation: [0, 0, 0.3510699549405101, 0.9363492333195282]
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - position: [0.1012762141774346, 0.5902567402815591, 1.355112050218597]
          orientation: [0, 0, 0.6122594756815272, 0.7906569005821562]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [-0.4460265803099395, 0.9069688540334679, 1.355112050218597]
          orientation: [-0, -0, -0.9981211436989692, 0.06127138403089671]
    - primitive_poses:
        - orientation: [0, 0, 0.8108435516456292, 0.5852629620561188]
          position: [-1.264822554767636, 1.118518546236192, 0.8051120502185967]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.9813814773260999, 0.2643164883957883, 0.8051120502185967]
          orientation: [0, 0, 0.8108435516456292, 0.5852629620561188]
      id: table_leg_left_front
    - primitive_poses:
        - position: [0.348670221153127, 1.653907248070206, 0.8051120502185967]
          orientation: [0, 0, 0.8108435516456292, 0.5852629620561188]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.8108435516456292, 0.5852629620561188]
          position: [0.6321112985946634, 0.7997051902298015, 0.8051120502185967]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.8108435516456292, 0.5852629620561188]
          position: [-0.3163556280864864, 0.959111868232997, 1.155112050218597]
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]