fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9125541971031187, 0.4524829461183476, 0.4400000000000001]
          orientation: [0, 0, 0.1614220898381221, 0.9868854588615101]
    - primitive_poses:
        - position: [0.6103305284302867, 0.4100283431794556, 1.44]
          orientation: [0, 0, 0.1614220898381221, 0.9868854588615101]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.6138269946641929, 0.3996261323243165, 0.4400000000000001]
          orientation: [0, 0, 0.1614220898381221, 0.9868854588615101]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.014635681938529, 0.1487839944835915, 0.6900000000000001]
          orientation: [0, 0, 0.1614220898381221, 0.9868854588615101]
      id: Can3
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1614220898381221, 0.9868854588615101]
          position: [0.7985370009278413, -0.1498979596220819, 0.6900000000000001]
    - primitive_poses:
        - position: [0.9165129508235847, 0.440705400399609, 0.9400000000000001]
          orientation: [0, 0, 0.1614220898381221, 0.9868854588615101]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - primitive_poses:
        - position: [0.6164766560037499, 0.3917432202339597, 0.9400000000000001]
          orientation: [0, 0, 0.1614220898381221, 0.9868854588615101]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
    - primitive_poses:
        - position: [1.026438867412283, 0.1136687621757048, 1.19]
          orientation: [0, 0, 0.1614220898381221, 0.9868854588615101]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1614220898381221, 0.9868854588615101]
          position: [0.7026250394824657, 0.1354462650153067, 1.19]
      id: Can8
    - primitive_poses:
        - orientation: [0, 0, 0.1614220898381221, 0.9868854588615101]
          position: [0.9020839959498651, 0.4836324647482437, 1.44]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.1614220898381221, 0.98688545886151]
          position: [1.313267280752561, -0.1119378856913023, 0.82]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.1614220898381221, 0.98688545886151]
          position: [0.9946570543520028, 0.8359479321332843, 0.82]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.1614220898381221, 0.98688545886151]
          position: [0.7445357900578088, -0.3031040215316371, 0.82]
    - primitive_poses:
        - position: [0.4259255636572508, 0.6447817962929495, 0.82]
          orientation: [0, 0, 0.1614220898381221, 0.98688545886151]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8695964222049057, 0.2664219553008236, 0.35]
          orientation: [0, 0, 0.1614220898381221, 0.98688545886151]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1614220898381221, 0.98688545886151]
          position: [0.8695964222049057, 0.2664219553008236, 0.85]
    - primitive_poses:
        - position: [0.8695964222049057, 0.2664219553008236, 0.6]
          orientation: [0, 0, 0.1614220898381221, 0.98688545886151]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.8695964222049057, 0.2664219553008236, 1.1]
          orientation: [0, 0, 0.1614220898381221, 0.98688545886151]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.8695964222049057, 0.2664219553008236, 1.35]
          orientation: [0, 0, 0.1614220898381221, 0.98688545886151]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.1614220898381221, 0.98688545886151]
          position: [0.8695964222049057, 0.2664219553008236, 1.6]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.1614220898381221, 0.98688545886151]
          position: [0.8695964222049057, 0.2664219553008236, 0.9]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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