world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
          position: [-1.027965275364935, 0.4818616230954485, 0.4400000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
          position: [-0.7807771026956947, 0.3117544400006522, 1.44]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.6900241682157721, 0.4496476125354463, 0.4400000000000001]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
          position: [-0.8601110089096723, 0.7369052473888025, 0.6900000000000001]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.4231541886602184, 0.8551391632615787, 0.6900000000000001]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.9674821190303058, 0.5737618394321995, 0.9400000000000001]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
    - primitive_poses:
        - position: [-0.6998734406392511, 0.4346822846436695, 0.9400000000000001]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.8595937913486039, 0.7376911257826544, 1.19]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.5156813071508222, 0.7145502336882346, 1.19]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
    - id: Can9
      primitive_poses:
        - position: [-1.030010718370154, 0.4787537056837955, 1.44]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitive_poses:
        - position: [-0.7853415866343579, 1.21430818777151, 0.82]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [-1.335100735954272, 0.3789849702448784, 0.82]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
          position: [-0.284147656118379, 0.8844526981795613, 0.82]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
          position: [-0.8339068054382933, 0.04912948065292971, 0.82]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
          position: [-0.8096241960363255, 0.6317188342122197, 0.35]
    - primitive_poses:
        - position: [-0.8096241960363255, 0.6317188342122197, 0.85]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.8096241960363255, 0.6317188342122197, 0.6]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
    - primitive_poses:
        - orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
          position: [-0.8096241960363255, 0.6317188342122197, 1.1]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [-0.8096241960363255, 0.6317188342122197, 1.35]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.8096241960363255, 0.6317188342122197, 1.6]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.8096241960363255, 0.6317188342122197, 0.9]
          orientation: [0, 0, 0.957946558406739, 0.2869466696734503]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""