robot_model_name: ur5_robotiq85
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
          position: [0.5690670667193195, 0.8778643647014456, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can10
      primitive_poses:
        - position: [0.3030498688432318, 0.7169800741007638, 1.44]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
          position: [0.284235901839818, 0.7349146079273059, 0.4400000000000001]
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - position: [0.9537655185339269, 0.5111481162975059, 0.6900000000000001]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - position: [0.5209168727756154, 0.5092969655355308, 0.6900000000000001]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
    - id: Can5
      primitive_poses:
        - position: [0.4011793794641011, 1.037904371447087, 0.9400000000000001]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.425235987326077, 0.6005053787498665, 0.9400000000000001]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
          position: [0.9916815757663366, 0.4750043933452774, 1.19]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
          position: [0.5802052427258064, 0.452779949416639, 1.19]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3997362337239208, 1.03928005931181, 1.44]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
          position: [1.176595358377667, 0.5750454048665617, 0.82]
      id: leg_bl
    - primitive_poses:
        - orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
          position: [0.4527739486206812, 1.265032771980925, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
    - primitive_poses:
        - position: [0.7626029381090491, 0.1407525590123705, 0.82]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
    - id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
          position: [0.03878152835206346, 0.830739926126733, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
          position: [0.607688443364865, 0.7028926654966473, 0.35]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
    - primitive_poses:
        - position: [0.607688443364865, 0.7028926654966473, 0.85]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.607688443364865, 0.7028926654966473, 0.6]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.607688443364865, 0.7028926654966473, 1.1]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.607688443364865, 0.7028926654966473, 1.35]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.607688443364865, 0.7028926654966473, 1.6]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.607688443364865, 0.7028926654966473, 0.9]
          orientation: [0, 0, 0.3937084155092684, 0.9192353798441296]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]