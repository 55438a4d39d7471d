robot_model_name: ur5_robotiq85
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.862252429904859, 0.5064787726283969]
          position: [-0.7142396866995073, 0.8135084519056127, 0.4400000000000001]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.862252429904859, 0.5064787726283969]
          position: [-0.6826375090466703, 0.4876521773019057, 1.44]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.862252429904859, 0.5064787726283969]
          position: [-0.592055864922154, 0.5381539339262296, 0.4400000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.862252429904859, 0.5064787726283969]
          position: [-0.3104406791188921, 1.038637498779033, 0.6900000000000001]
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, 0.862252429904859, 0.5064787726283969]
          position: [0.04033078497233347, 0.8907268751011742, 0.6900000000000001]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.862252429904859, 0.5064787726283969]
          position: [-0.779944414978588, 0.7768762597138243, 0.9400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.862252429904859, 0.5064787726283969]
          position: [-0.3703124047424867, 0.6617820085462407, 0.9400000000000001]
      id: Can6
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.0743264604075459, 1.170277666322376, 1.19]
          orientation: [0, 0, 0.862252429904859, 0.5064787726283969]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.06550304369864861, 0.8317216063205015, 1.19]
          orientation: [0, 0, 0.862252429904859, 0.5064787726283969]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.5147585255336025, 0.9247246828507014, 1.44]
          orientation: [0, 0, 0.862252429904859, 0.5064787726283969]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1076400215634712, 1.380688011789554, 0.82]
          orientation: [0, 0, 0.8622524299048584, 0.506478772628397]
    - primitive_poses:
        - position: [-0.9810651263516025, 0.8937295060358891, 0.82]
          orientation: [0, 0, 0.8622524299048584, 0.506478772628397]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.1845350818887278, 0.8566329489166754, 0.82]
          orientation: [0, 0, 0.8622524299048584, 0.506478772628397]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.6888900228994033, 0.3696744431630102, 0.82]
          orientation: [0, 0, 0.8622524299048584, 0.506478772628397]
    - primitive_poses:
        - position: [-0.3982650222314372, 0.8751812274762822, 0.35]
          orientation: [0, 0, 0.8622524299048584, 0.506478772628397]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.3982650222314372, 0.8751812274762822, 0.85]
          orientation: [0, 0, 0.8622524299048584, 0.506478772628397]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.3982650222314372, 0.8751812274762822, 0.6]
          orientation: [0, 0, 0.8622524299048584, 0.506478772628397]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.3982650222314372, 0.8751812274762822, 1.1]
          orientation: [0, 0, 0.8622524299048584, 0.506478772628397]
    - primitive_poses:
        - position: [-0.3982650222314372, 0.8751812274762822, 1.35]
          orientation: [0, 0, 0.8622524299048584, 0.506478772628397]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.3982650222314372, 0.8751812274762822, 1.6]
          orientation: [0, 0, 0.8622524299048584, 0.506478772628397]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.3982650222314372, 0.8751812274762822, 0.9]
          orientation: [0, 0, 0.8622524299048584, 0.506478772628397]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]