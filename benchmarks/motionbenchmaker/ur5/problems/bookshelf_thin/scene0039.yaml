name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.08242504623991828, 1.198418171908931, 0.4400000000000001]
          orientation: [0, 0, 0.5564169059040811, 0.8309032596061524]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.04918584423947282, 0.9281747758159776, 1.44]
          orientation: [0, 0, 0.5564169059040811, 0.8309032596061524]
      id: Can10
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [-0.02779675847342545, 0.9193661349530536, 0.4400000000000001]
          orientation: [0, 0, 0.5564169059040811, 0.8309032596061524]
    - primitive_poses:
        - position: [0.5888325575583709, 0.9898649898663283, 0.6900000000000001]
          orientation: [0, 0, 0.5564169059040811, 0.8309032596061524]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.5564169059040811, 0.8309032596061524]
          position: [0.3209703320210814, 0.775733813376706, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.02113234226425076, 1.223660270741234, 0.9400000000000001]
          orientation: [0, 0, 0.5564169059040811, 0.8309032596061524]
      id: Can5
    - primitive_poses:
        - orientation: [0, 0, 0.5564169059040811, 0.8309032596061524]
          position: [-0.02196157483476927, 0.9169630384577503, 0.9400000000000001]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.5564169059040811, 0.8309032596061524]
          position: [0.4245251459590496, 1.05753150893712, 1.19]
    - primitive_poses:
        - orientation: [0, 0, 0.5564169059040811, 0.8309032596061524]
          position: [0.5427651544219585, 0.6843923246775208, 1.19]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
    - id: Can9
      primitive_poses:
        - orientation: [0, 0, 0.5564169059040811, 0.8309032596061524]
          position: [0.2348007638529764, 1.135665467685623, 1.44]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.556416905904081, 0.8309032596061524]
          position: [0.8816560136276923, 1.085568231138551, 0.82]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.04300122800364903, 1.466368684786809, 0.82]
          orientation: [0, 0, 0.556416905904081, 0.8309032596061524]
    - primitive_poses:
        - position: [0.6531757414387374, 0.5307738861597455, 0.82]
          orientation: [0, 0, 0.556416905904081, 0.8309032596061524]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fr
      primitive_poses:
        - position: [-0.271481500192604, 0.9115743398080036, 0.82]
          orientation: [0, 0, 0.556416905904081, 0.8309032596061524]
    - primitive_poses:
        - orientation: [0, 0, 0.556416905904081, 0.8309032596061524]
          position: [0.3050872567175442, 0.9985712854732771, 0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.556416905904081, 0.8309032596061524]
          position: [0.3050872567175442, 0.9985712854732771, 0.85]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3050872567175442, 0.9985712854732771, 0.6]
          orientation: [0, 0, 0.556416905904081, 0.8309032596061524]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3050872567175442, 0.9985712854732771, 1.1]
          orientation: [0, 0, 0.556416905904081, 0.8309032596061524]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3050872567175442, 0.9985712854732771, 1.35]
          orientation: [0, 0, 0.556416905904081, 0.8309032596061524]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3050872567175442, 0.9985712854732771, 1.6]
          orientation: [0, 0, 0.556416905904081, 0.8309032596061524]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.3050872567175442, 0.9985712854732771, 0.9]
          orientation: [0, 0, 0.556416905904081, 0.8309032596061524]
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