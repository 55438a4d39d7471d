robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.522583829020745, 0.8525879084563756]
          position: [0.07369516256331562, 1.097465014744809, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
      primitive_poses:
        - position: [0.04204249341310399, 0.7769213125939011, 1.44]
          orientation: [0, 0, 0.522583829020745, 0.8525879084563756]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.522583829020745, 0.8525879084563756]
          position: [0.1582982193439245, 0.7177153471139387, 0.4400000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.522583829020745, 0.8525879084563756]
          position: [0.7297566647776164, 0.7633502488540861, 0.6900000000000001]
      id: Can3
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5307227688964493, 0.5280493771313652, 0.6900000000000001]
          orientation: [0, 0, 0.522583829020745, 0.8525879084563756]
    - id: Can5
      primitive_poses:
        - position: [0.09388351058865776, 1.087183623211482, 0.9400000000000001]
          orientation: [0, 0, 0.522583829020745, 0.8525879084563756]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.0006781885066263343, 0.7986778256496547, 0.9400000000000001]
          orientation: [0, 0, 0.522583829020745, 0.8525879084563756]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5653879674074976, 0.8470588777802222, 1.19]
          orientation: [0, 0, 0.522583829020745, 0.8525879084563756]
    - primitive_poses:
        - position: [0.6313961641761408, 0.4767790803958146, 1.19]
          orientation: [0, 0, 0.522583829020745, 0.8525879084563756]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - primitive_poses:
        - orientation: [0, 0, 0.522583829020745, 0.8525879084563756]
          position: [0.2051840249033672, 1.030501215909325, 1.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.5225838290207448, 0.8525879084563756]
          position: [0.9918094153193695, 0.854336095457161, 0.82]
      id: leg_bl
    - primitive_poses:
        - position: [0.1007121077635274, 1.308148378749195, 0.82]
          orientation: [0, 0, 0.5225838290207448, 0.8525879084563756]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
    - primitive_poses:
        - position: [0.7195220453441491, 0.3196777109236558, 0.82]
          orientation: [0, 0, 0.5225838290207448, 0.8525879084563756]
      id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fr
      primitive_poses:
        - position: [-0.1715752622116931, 0.7734899942156896, 0.82]
          orientation: [0, 0, 0.5225838290207448, 0.8525879084563756]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4101170765538382, 0.8139130448364253, 0.35]
          orientation: [0, 0, 0.5225838290207448, 0.8525879084563756]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4101170765538382, 0.8139130448364253, 0.85]
          orientation: [0, 0, 0.5225838290207448, 0.8525879084563756]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4101170765538382, 0.8139130448364253, 0.6]
          orientation: [0, 0, 0.5225838290207448, 0.8525879084563756]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4101170765538382, 0.8139130448364253, 1.1]
          orientation: [0, 0, 0.5225838290207448, 0.8525879084563756]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4101170765538382, 0.8139130448364253, 1.35]
          orientation: [0, 0, 0.5225838290207448, 0.8525879084563756]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4101170765538382, 0.8139130448364253, 1.6]
          orientation: [0, 0, 0.5225838290207448, 0.8525879084563756]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.4101170765538382, 0.8139130448364253, 0.9]
          orientation: [0, 0, 0.5225838290207448, 0.8525879084563756]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: ur5_robotiq85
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