fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.4683170574708281, 0.7326209968330395, 1.190964614104913]
          orientation: [0, 0, 0.4284422837308046, 0.9035691503761806]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.07699559644337758, 0.9970314328687579]
          position: [0.1686533075739932, 0.8631405797843621, 1.240964614104913]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.2234920279917417, 0.9747057573566181]
          position: [0.7775547430748535, 1.088882602513677, 1.240964614104913]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitive_poses:
        - position: [0.7869859427863393, 0.6894362460112876, 1.290964614104913]
          orientation: [0, 0, 0.5789598871447006, 0.8153560259649743]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.193597688970024, 0.7097486410500899, 1.290964614104913]
          orientation: [0, 0, 0.3268723035865201, 0.945068514525821]
    - primitive_poses:
        - position: [0.4455899808557873, 0.5405504594392589, 1.290964614104913]
          orientation: [0, 0, 0.4256962390010716, 0.904866129380663]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - position: [0.3475046005490428, 0.9610779455655369, 1.290964614104913]
          orientation: [0, 0, 0.5059533603220843, 0.8625608367986523]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.1970719710085724, 1.738071402544917, 0.740964614104913]
          orientation: [0, 0, 0.4284422837308046, 0.9035691503761806]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.3725150061121866, 1.041242388012344, 0.740964614104913]
          orientation: [0, 0, 0.4284422837308046, 0.9035691503761806]
    - primitive_poses:
        - position: [1.513304554014542, 0.6621848902057058, 0.740964614104913]
          orientation: [0, 0, 0.4284422837308046, 0.9035691503761806]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9437175768937837, -0.03464412432686675, 0.740964614104913]
          orientation: [0, 0, 0.4284422837308046, 0.9035691503761806]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.570394773951178, 0.8517136391090251, 1.090964614104913]
          orientation: [0, 0, 0.4284422837308046, 0.9035691503761806]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]