world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.5853382054323187, 1.028763480650268, 0.4400000000000001]
          orientation: [0, 0, 0.8468939250302201, 0.5317618637575552]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8468939250302201, 0.5317618637575552]
          position: [-0.5360676169185139, 0.7194523799393386, 1.44]
      id: Can10
    - primitive_poses:
        - orientation: [0, 0, 0.8468939250302201, 0.5317618637575552]
          position: [-0.7600877389896609, 0.6113937971760329, 0.4400000000000001]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [-0.2302651942879009, 1.200036873446563, 0.6900000000000001]
          orientation: [0, 0, 0.8468939250302201, 0.5317618637575552]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.1492704862936781, 0.9060282525252784, 0.6900000000000001]
          orientation: [0, 0, 0.8468939250302201, 0.5317618637575552]
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.7389074480271532, 0.9546876585437085, 0.9400000000000001]
          orientation: [0, 0, 0.8468939250302201, 0.5317618637575552]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8468939250302201, 0.5317618637575552]
          position: [-0.6902110492272534, 0.6450995910757384, 0.9400000000000001]
      id: Can6
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.8468939250302201, 0.5317618637575552]
          position: [-0.1743160349206889, 1.227024569070169, 1.19]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitive_poses:
        - position: [-0.2345948578718787, 0.8648710985041684, 1.19]
          orientation: [0, 0, 0.8468939250302201, 0.5317618637575552]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.8468939250302201, 0.5317618637575552]
          position: [-0.6472359807598548, 0.9989064043472262, 1.44]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
    - id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.8468939250302197, 0.5317618637575553]
          position: [-0.1373134945432519, 1.466924696101551, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitive_poses:
        - orientation: [0, 0, 0.8468939250302197, 0.5317618637575553]
          position: [-1.038005278501294, 1.032466055595368, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitive_poses:
        - orientation: [0, 0, 0.8468939250302197, 0.5317618637575553]
          position: [0.1233616897604576, 0.9265096257267256, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.8468939250302197, 0.5317618637575553]
          position: [-0.7773300941975841, 0.492050985220543, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
    - primitive_poses:
        - position: [-0.457321794370418, 0.9794878406610469, 0.35]
          orientation: [0, 0, 0.8468939250302197, 0.5317618637575553]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle
      primitive_poses:
        - orientation: [0, 0, 0.8468939250302197, 0.5317618637575553]
          position: [-0.457321794370418, 0.9794878406610469, 0.85]
    - primitive_poses:
        - orientation: [0, 0, 0.8468939250302197, 0.5317618637575553]
          position: [-0.457321794370418, 0.9794878406610469, 0.6]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.457321794370418, 0.9794878406610469, 1.1]
          orientation: [0, 0, 0.8468939250302197, 0.5317618637575553]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.457321794370418, 0.9794878406610469, 1.35]
          orientation: [0, 0, 0.8468939250302197, 0.5317618637575553]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.457321794370418, 0.9794878406610469, 1.6]
          orientation: [0, 0, 0.8468939250302197, 0.5317618637575553]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.457321794370418, 0.9794878406610469, 0.9]
          orientation: [0, 0, 0.8468939250302197, 0.5317618637575553]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85