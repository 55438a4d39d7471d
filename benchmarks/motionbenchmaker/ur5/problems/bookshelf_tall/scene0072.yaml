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
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.3532168206878378, 1.054188125265153, 1.38]
          orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
          position: [0.3719527612892081, 0.7981330501934115, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
          position: [0.5157263455154797, 0.4556720655150768, 1.38]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
          position: [0.5486011456732939, 0.9191699032816696, 0.7799999999999999]
    - primitive_poses:
        - orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
          position: [0.340364043647475, 0.8199620914486021, 0.7799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitive_poses:
        - position: [0.6233408383383618, 0.3813062355966254, 0.7799999999999999]
          orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.002769273330507, 0.6053219368063186, 1.08]
          orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6159164373190298, 0.6295445937317534, 1.08]
          orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
          position: [0.3534022795983195, 0.567844353475721, 1.08]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
          position: [0.7190784842208076, 0.9229172876652255, 0.6999999999999998]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.7190784842208076, 0.9229172876652255, 1]
          orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
    - primitive_poses:
        - orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
          position: [0.7190784842208076, 0.9229172876652255, 1.3]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.7190784842208076, 0.9229172876652255, 1.6]
          orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [1.130418628165424, 0.6386651355544241, 0.82]
          orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
    - primitive_poses:
        - position: [0.307738340276191, 1.207169439776027, 0.82]
          orientation: [0, 0, 0.4644866498503467, 0.8855801217906834]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]