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
robot_model_name: ur5_robotiq85
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [-0.3699829362420768, 0.8257413019147923, 1.38]
          orientation: [0, 0, 0.863869893930525, 0.503715005097589]
    - primitive_poses:
        - position: [0.02972350257460557, 0.8221475090836067, 1.38]
          orientation: [0, 0, 0.863869893930525, 0.503715005097589]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.417088379436928, 0.3394641089873416, 1.38]
          orientation: [0, 0, 0.863869893930525, 0.503715005097589]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.863869893930525, 0.503715005097589]
          position: [-0.1610867417766615, 0.9439667357928085, 0.7799999999999999]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.863869893930525, 0.503715005097589]
          position: [-0.1996101142813974, 0.6923554541110376, 0.7799999999999999]
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      primitive_poses:
        - position: [-0.2180055715222207, 0.452135627028168, 0.7799999999999999]
          orientation: [0, 0, 0.863869893930525, 0.503715005097589]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.863869893930525, 0.503715005097589]
          position: [-0.2844810056849315, 0.8741313784472783, 1.08]
    - id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.863869893930525, 0.503715005097589]
          position: [-0.4848275311505044, 0.5309357932827987, 1.08]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.863869893930525, 0.503715005097589]
          position: [-0.3357906764314962, 0.3854747902048712, 1.08]
      id: Can9
    - primitive_poses:
        - orientation: [0, 0, 0.8638698939305247, 0.5037150050975892]
          position: [-0.3941321608573749, 0.9269784062847114, 0.6999999999999998]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.3941321608573749, 0.9269784062847114, 1]
          orientation: [0, 0, 0.8638698939305247, 0.5037150050975892]
      id: shelf_middle_bottom
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_top
      primitive_poses:
        - position: [-0.3941321608573749, 0.9269784062847114, 1.3]
          orientation: [0, 0, 0.8638698939305247, 0.5037150050975892]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.3941321608573749, 0.9269784062847114, 1.6]
          orientation: [0, 0, 0.8638698939305247, 0.5037150050975892]
      id: shelf_top
    - primitive_poses:
        - orientation: [0, 0, 0.8638698939305247, 0.5037150050975892]
          position: [0.04101206716749309, 1.173249599924247, 0.82]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.8638698939305247, 0.5037150050975892]
          position: [-0.8292763888822429, 0.6807072126451755, 0.82]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_right
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]