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
world:
  collision_objects:
    - primitive_poses:
        - position: [1.014713362213483, 0.3937670611851248, 0.4400000000000001]
          orientation: [0, 0, 0.002378293488611995, 0.9999971718560419]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.002378293488611995, 0.9999971718560419]
          position: [0.7154195962748343, 0.2445798708114827, 1.44]
      id: Can10
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.002378293488611995, 0.9999971718560419]
          position: [0.7161220662682877, 0.09689750176145345, 0.4400000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.017635287375658, -0.2205180102890213, 0.6900000000000001]
          orientation: [0, 0, 0.002378293488611995, 0.9999971718560419]
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [0.717904152830232, -0.2777558895191785, 0.6900000000000001]
          orientation: [0, 0, 0.002378293488611995, 0.9999971718560419]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.015216534313082, 0.2879836848116322, 0.9400000000000001]
          orientation: [0, 0, 0.002378293488611995, 0.9999971718560419]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7147491165563501, 0.3855368286154337, 0.9400000000000001]
          orientation: [0, 0, 0.002378293488611995, 0.9999971718560419]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.017920819307922, -0.2805462429381456, 1.19]
          orientation: [0, 0, 0.002378293488611995, 0.9999971718560419]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7173517679284698, -0.1616263584645012, 1.19]
          orientation: [0, 0, 0.002378293488611995, 0.9999971718560419]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.015885219976243, 0.1474038966273453, 1.44]
          orientation: [0, 0, 0.002378293488611995, 0.9999971718560419]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.219174610667593, -0.5436588927396022, 0.82]
          orientation: [0, 0, 0.002378293488611994, 0.9999971718560419]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.214418037142682, 0.456329794700562, 0.82]
          orientation: [0, 0, 0.002378293488611994, 0.9999971718560419]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6191813982034949, -0.546512836854549, 0.82]
          orientation: [0, 0, 0.002378293488611994, 0.9999971718560419]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6144248246785835, 0.4534758505856152, 0.82]
          orientation: [0, 0, 0.002378293488611994, 0.9999971718560419]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9167997176730885, -0.04509152107699355, 0.35]
          orientation: [0, 0, 0.002378293488611994, 0.9999971718560419]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9167997176730885, -0.04509152107699355, 0.85]
          orientation: [0, 0, 0.002378293488611994, 0.9999971718560419]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9167997176730885, -0.04509152107699355, 0.6]
          orientation: [0, 0, 0.002378293488611994, 0.9999971718560419]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9167997176730885, -0.04509152107699355, 1.1]
          orientation: [0, 0, 0.002378293488611994, 0.9999971718560419]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9167997176730885, -0.04509152107699355, 1.35]
          orientation: [0, 0, 0.002378293488611994, 0.9999971718560419]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9167997176730885, -0.04509152107699355, 1.6]
          orientation: [0, 0, 0.002378293488611994, 0.9999971718560419]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.9167997176730885, -0.04509152107699355, 0.9]
          orientation: [0, 0, 0.002378293488611994, 0.9999971718560419]
name: ""
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]