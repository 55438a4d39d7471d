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
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.7826844395977863, 0.6224187240206545]
          position: [-0.319228173399932, 0.7044298729923023, 0.3617763730484894]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.7826844395977861, 0.6224187240206545]
          position: [-0.145285028673366, 0.7446327202280388, 0.2517763730484895]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [-0.2241014810653162, 1.085642935371731, 0.6117763730484893]
          orientation: [0, 0, 0.7826844395977861, 0.6224187240206545]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - orientation: [-0.2996984685704143, 0.2383309657905063, 0.7230323367077359, 0.5749812333953728]
          position: [-0.1678040150710661, 0.8420642102690939, 1.16177637304849]
    - primitive_poses:
        - orientation: [0, 0, 0.7826844395977861, 0.6224187240206545]
          position: [-0.06646857628141579, 0.4036225050843464, 0.5117763730484892]
      id: side_front
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.1957251864703265, 0.8234491726199892, 0.6117763730484893]
          orientation: [0, 0, 0.7826844395977861, 0.6224187240206545]
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.7826844395977861, 0.6224187240206545]
          position: [-0.4862952438170585, 0.6658162678360886, 0.6117763730484893]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box