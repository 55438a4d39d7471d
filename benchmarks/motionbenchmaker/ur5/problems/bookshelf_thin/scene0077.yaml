world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.818476854977646, 0.8652747369085951, 0.4400000000000001]
          orientation: [0, 0, 0.3119421618037626, 0.9501010934049047]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3119421618037626, 0.9501010934049047]
          position: [0.5914178113726438, 0.6676710061353723, 1.44]
    - primitive_poses:
        - position: [0.6590699253897804, 0.5757508881488089, 0.4400000000000001]
          orientation: [0, 0, 0.3119421618037626, 0.9501010934049047]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3119421618037626, 0.9501010934049047]
          position: [1.154300066598538, 0.4089858288191922, 0.6900000000000001]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8073518273461653, 0.3742776582117465, 0.6900000000000001]
          orientation: [0, 0, 0.3119421618037626, 0.9501010934049047]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.3119421618037626, 0.9501010934049047]
          position: [0.8184601839408846, 0.8652973881396517, 0.9400000000000001]
    - primitive_poses:
        - position: [0.6199366521637349, 0.6289219552233331, 0.9400000000000001]
          orientation: [0, 0, 0.3119421618037626, 0.9501010934049047]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      primitive_poses:
        - position: [1.03687608886637, 0.5685318540159563, 1.19]
          orientation: [0, 0, 0.3119421618037626, 0.9501010934049047]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3119421618037626, 0.9501010934049047]
          position: [0.9098698552719875, 0.2349846093603184, 1.19]
    - primitive_poses:
        - orientation: [0, 0, 0.3119421618037626, 0.9501010934049047]
          position: [0.7062197084120164, 1.017800497663593, 1.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
    - id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.3119421618037626, 0.9501010934049046]
          position: [1.402884217081819, 0.408638734857076, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8101310390641301, 1.214022910235467, 0.82]
          orientation: [0, 0, 0.3119421618037626, 0.9501010934049046]
    - primitive_poses:
        - orientation: [0, 0, 0.3119421618037626, 0.9501010934049046]
          position: [0.9196537118547846, 0.05298682804646274, 0.82]
      id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.3269005338370956, 0.8583710034248532, 0.82]
          orientation: [0, 0, 0.3119421618037626, 0.9501010934049046]
    - id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.3119421618037626, 0.9501010934049046]
          position: [0.8648923754594573, 0.6335048691409647, 0.35]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.8648923754594573, 0.6335048691409647, 0.85]
          orientation: [0, 0, 0.3119421618037626, 0.9501010934049046]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.3119421618037626, 0.9501010934049046]
          position: [0.8648923754594573, 0.6335048691409647, 0.6]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8648923754594573, 0.6335048691409647, 1.1]
          orientation: [0, 0, 0.3119421618037626, 0.9501010934049046]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8648923754594573, 0.6335048691409647, 1.35]
          orientation: [0, 0, 0.3119421618037626, 0.9501010934049046]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8648923754594573, 0.6335048691409647, 1.6]
          orientation: [0, 0, 0.3119421618037626, 0.9501010934049046]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.8648923754594573, 0.6335048691409647, 0.9]
          orientation: [0, 0, 0.3119421618037626, 0.9501010934049046]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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