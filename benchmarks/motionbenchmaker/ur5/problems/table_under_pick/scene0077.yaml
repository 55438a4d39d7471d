name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.09028593386270896, 0.9959158850759127]
          position: [0.8664727859364056, 0.15508721139249, 1.293268656513744]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.3595364203718754, 0.9331310531893031]
          position: [0.7959289191897883, 0.4660152018983821, 1.343268656513744]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - id: Object1
      primitive_poses:
        - position: [1.271951838236007, 0.1336042199435485, 1.343268656513744]
          orientation: [0, 0, 0.5623731282402618, 0.826883585901463]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.06868015090615123, 0.9976387306392571]
          position: [1.133554545093989, 0.05573577362213838, 1.393268656513744]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.08388470355901215, 0.9964754670882855]
          position: [0.5651554161713732, 0.2974300906856382, 1.393268656513744]
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, -0.4529935036803913, 0.8915138168437792]
          position: [0.6569838822551187, -0.1761246621856505, 1.393268656513744]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4578324587857743, 0.8890384916763572]
          position: [1.019227154635072, 0.3552590521893315, 1.393268656513744]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.341314649334759, 1.103772620793488, 0.8432686565137437]
          orientation: [0, 0, 0.09028593386270896, 0.9959158850759127]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.09028593386270896, 0.9959158850759127]
          position: [0.4559874390709896, 0.9419216684744743, 0.8432686565137437]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.647033114826228, -0.5685121097047434, 0.8432686565137437]
          orientation: [0, 0, 0.09028593386270896, 0.9959158850759127]
    - primitive_poses:
        - position: [0.7617059045624589, -0.7303630620237567, 0.8432686565137437]
          orientation: [0, 0, 0.09028593386270896, 0.9959158850759127]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.09028593386270896, 0.9959158850759127]
          position: [1.051510276948609, 0.1867047793848655, 1.193268656513744]