robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [-1.174636009656514, -0.2814503972829464, 0.4400000000000001]
          orientation: [0, 0, 0.9990297506759203, 0.04404040490741253]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.8594645928596238, -0.1229325794760375, 1.44]
          orientation: [0, 0, 0.9990297506759203, 0.04404040490741253]
      id: Can10
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9990297506759203, 0.04404040490741253]
          position: [-0.8695484123952149, -0.2370829670292399, 0.4400000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9990297506759203, 0.04404040490741253]
          position: [-1.127238950133603, 0.2550916039226894, 0.6900000000000001]
      id: Can3
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - position: [-0.8298204026379854, 0.2126442116949434, 0.6900000000000001]
          orientation: [0, 0, 0.9990297506759203, 0.04404040490741253]
    - primitive_poses:
        - position: [-1.153840995639112, -0.04604764132500122, 0.9400000000000001]
          orientation: [0, 0, 0.9990297506759203, 0.04404040490741253]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.8548890625782435, -0.07113687319256801, 0.9400000000000001]
          orientation: [0, 0, 0.9990297506759203, 0.04404040490741253]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9990297506759203, 0.04404040490741253]
          position: [-1.132794329641816, 0.192203853737414, 1.19]
    - primitive_poses:
        - position: [-0.8272436358819064, 0.2418136075575379, 1.19]
          orientation: [0, 0, 0.9990297506759203, 0.04404040490741253]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.182075180434226, -0.3656629542761698, 1.44]
          orientation: [0, 0, 0.9990297506759203, 0.04404040490741253]
    - primitive_poses:
        - orientation: [0, 0, 0.9990297506759201, 0.04404040490741253]
          position: [-1.299145877652431, 0.5819261390996323, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_bl
    - primitive_poses:
        - position: [-1.387141227121069, -0.4141947463715502, 0.82]
          orientation: [0, 0, 0.9990297506759201, 0.04404040490741253]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [-0.7014733463697213, 0.5291289294184496, 0.82]
          orientation: [0, 0, 0.9990297506759201, 0.04404040490741253]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [-0.7894686958383589, -0.4669919560527329, 0.82]
          orientation: [0, 0, 0.9990297506759201, 0.04404040490741253]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.9990297506759201, 0.04404040490741253]
          position: [-1.044307286745395, 0.0574670915234497, 0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.9990297506759201, 0.04404040490741253]
          position: [-1.044307286745395, 0.0574670915234497, 0.85]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9990297506759201, 0.04404040490741253]
          position: [-1.044307286745395, 0.0574670915234497, 0.6]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9990297506759201, 0.04404040490741253]
          position: [-1.044307286745395, 0.0574670915234497, 1.1]
    - id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.9990297506759201, 0.04404040490741253]
          position: [-1.044307286745395, 0.0574670915234497, 1.35]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9990297506759201, 0.04404040490741253]
          position: [-1.044307286745395, 0.0574670915234497, 1.6]
    - primitive_poses:
        - orientation: [0, 0, 0.9990297506759201, 0.04404040490741253]
          position: [-1.044307286745395, 0.0574670915234497, 0.9]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]