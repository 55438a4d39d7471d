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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.7684634235536892, 0.4969116184380536, 1.306678275729468]
          orientation: [0, 0, 0.233534364416276, 0.972348548945637]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - position: [0.4796840533241616, 0.6921457458489726, 1.356678275729468]
          orientation: [0, 0, -0.1781599958506372, 0.9840015324573945]
    - primitive_poses:
        - orientation: [0, 0, 0.7586805713694117, 0.6514628083218437]
          position: [1.232700738744545, 0.6133580416063187, 1.356678275729468]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - position: [1.055571874885186, 0.3829936885011958, 1.406678275729468]
          orientation: [0, 0, -0.1265223265722582, 0.9919637598615904]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitive_poses:
        - position: [0.4909450473534965, 0.5257853138816854, 1.406678275729468]
          orientation: [0, 0, 0.3689688586541509, 0.929441757908183]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - id: Object4
      primitive_poses:
        - position: [0.6846221860026671, 0.1640801017698277, 1.406678275729468]
          orientation: [0, 0, 0.6715769314474582, 0.7409348319168265]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.8448838265681943, 0.5349498290526744]
          position: [0.7877049165653149, 0.7312526058022411, 1.406678275729468]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitive_poses:
        - orientation: [0, 0, 0.233534364416276, 0.972348548945637]
          position: [0.9390438693501202, 1.501327685566562, 0.8566782757294678]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.1372128082040853, 1.092589444902168, 0.8566782757294678]
          orientation: [0, 0, 0.233534364416276, 0.972348548945637]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.233534364416276, 0.972348548945637]
          position: [1.711104990605086, -0.01324209659817061, 0.8566782757294678]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9092739294590512, -0.4219803372625645, 0.8566782757294678]
          orientation: [0, 0, 0.233534364416276, 0.972348548945637]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.233534364416276, 0.972348548945637]
          position: [0.9241588994045857, 0.5396736741519985, 1.206678275729468]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: ur5_robotiq85