robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6849040697419895, 0.7286332515407602]
          position: [-0.03607881307760644, 1.024405695257017, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can10
      primitive_poses:
        - position: [-0.1261981668234604, 0.7294121287017995, 1.44]
          orientation: [0, 0, 0.6849040697419895, 0.7286332515407602]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [-0.07414630538659318, 0.7261884914410657, 0.4400000000000001]
          orientation: [0, 0, 0.6849040697419895, 0.7286332515407602]
    - primitive_poses:
        - orientation: [0, 0, 0.6849040697419895, 0.7286332515407602]
          position: [0.2131383813151704, 1.008971360889656, 0.6900000000000001]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.6849040697419895, 0.7286332515407602]
          position: [0.3878985189717735, 0.6975734742098876, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6849040697419895, 0.7286332515407602]
          position: [-0.07714180358600471, 1.026948777917001, 0.9400000000000001]
      id: Can5
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.02318991916209154, 0.7201603366044731, 0.9400000000000001]
          orientation: [0, 0, 0.6849040697419895, 0.7286332515407602]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6849040697419895, 0.7286332515407602]
          position: [0.2738702116375532, 1.005210162236324, 1.19]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.6849040697419895, 0.7286332515407602]
          position: [0.5052773059895701, 0.6903040582657671, 1.19]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
      primitive_poses:
        - position: [-0.1074770545389247, 1.028827478170673, 1.44]
          orientation: [0, 0, 0.6849040697419895, 0.7286332515407602]
    - id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.6688170239940765, 1.181133790301343, 0.82]
          orientation: [0, 0, 0.6849040697419891, 0.7286332515407602]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.3292707346651337, 1.242946620803064, 0.82]
          orientation: [0, 0, 0.6849040697419891, 0.7286332515407602]
    - primitive_poses:
        - position: [0.6317293256930436, 0.5822811351058164, 0.82]
          orientation: [0, 0, 0.6849040697419891, 0.7286332515407602]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fl
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.6849040697419891, 0.7286332515407602]
          position: [-0.3663584329661664, 0.6440939656075376, 0.82]
    - primitive_poses:
        - orientation: [0, 0, 0.6849040697419891, 0.7286332515407602]
          position: [0.151229295513955, 0.91261387795444, 0.35]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
    - id: shelf_middle
      primitive_poses:
        - orientation: [0, 0, 0.6849040697419891, 0.7286332515407602]
          position: [0.151229295513955, 0.91261387795444, 0.85]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6849040697419891, 0.7286332515407602]
          position: [0.151229295513955, 0.91261387795444, 0.6]
      id: shelf_middle_bottom
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.6849040697419891, 0.7286332515407602]
          position: [0.151229295513955, 0.91261387795444, 1.1]
    - primitive_poses:
        - position: [0.151229295513955, 0.91261387795444, 1.35]
          orientation: [0, 0, 0.6849040697419891, 0.7286332515407602]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.6849040697419891, 0.7286332515407602]
          position: [0.151229295513955, 0.91261387795444, 1.6]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.6849040697419891, 0.7286332515407602]
          position: [0.151229295513955, 0.91261387795444, 0.9]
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
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world