fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - position: [0.9201730212074795, 0.8014195417315413, 0.4400000000000001]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
          position: [0.614297293837515, 0.761952888644198, 1.44]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.7246005616046234, 0.4710315534651729, 0.4400000000000001]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
    - primitive_poses:
        - orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
          position: [1.140709272792009, 0.2197622430392485, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
          position: [0.8248492798878361, 0.2066287704532019, 0.6900000000000001]
    - id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
          position: [0.9459520872852893, 0.7334280807817223, 0.9400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.7044707536379763, 0.5241232771203502, 0.9400000000000001]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitive_poses:
        - position: [1.088587403157249, 0.3572320044808326, 1.19]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.8533190746511423, 0.1315405987926735, 1.19]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9070450459762752, 0.8360441558501627, 1.44]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
          position: [1.409477539742657, 0.07503060580783943, 0.82]
    - primitive_poses:
        - position: [1.054953134573309, 1.010077367279864, 0.82]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.848449482859442, -0.1376840372937691, 0.82]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
      id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.4939250776900944, 0.797362724178255, 0.82]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9517013087163755, 0.4361966649930472, 0.35]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9517013087163755, 0.4361966649930472, 0.85]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
          position: [0.9517013087163755, 0.4361966649930472, 0.6]
    - primitive_poses:
        - position: [0.9517013087163755, 0.4361966649930472, 1.1]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.9517013087163755, 0.4361966649930472, 1.35]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9517013087163755, 0.4361966649930472, 1.6]
          orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.1802127056119738, 0.9836276636695473]
          position: [0.9517013087163755, 0.4361966649930472, 0.9]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""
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