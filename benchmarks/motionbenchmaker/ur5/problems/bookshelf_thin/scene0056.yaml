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
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.4479837781958446, 0.8940416849752458]
          position: [0.4774408004219076, 1.058537456168817, 0.4400000000000001]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.1920868985096974, 0.8972691338481045, 1.44]
          orientation: [0, 0, 0.4479837781958446, 0.8940416849752458]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.4479837781958446, 0.8940416849752458]
          position: [0.1968369868883161, 0.8937193358845009, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.4479837781958446, 0.8940416849752458]
          position: [0.7422116714401017, 0.8606710116216901, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4479837781958446, 0.8940416849752458]
          position: [0.8777960730877481, 0.3848304511284316, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - primitive_poses:
        - orientation: [0, 0, 0.4479837781958446, 0.8940416849752458]
          position: [0.5265187166708487, 1.021860941276465, 0.9400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - id: Can6
      primitive_poses:
        - position: [0.3847293612235412, 0.7533051131104479, 0.9400000000000001]
          orientation: [0, 0, 0.4479837781958446, 0.8940416849752458]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4479837781958446, 0.8940416849752458]
          position: [0.8894478509503969, 0.7506396504059667, 1.19]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4479837781958446, 0.8940416849752458]
          position: [0.8422241508102941, 0.4114137748893859, 1.19]
    - primitive_poses:
        - orientation: [0, 0, 0.4479837781958446, 0.8940416849752458]
          position: [0.5212368951255503, 1.025808109807058, 1.44]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4479837781958444, 0.8940416849752457]
          position: [1.222361487323003, 0.75152710911245, 0.82]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.4479837781958444, 0.8940416849752457]
          position: [0.4213291435234244, 1.350148178059203, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
    - primitive_poses:
        - orientation: [0, 0, 0.4479837781958444, 0.8940416849752457]
          position: [0.8631888459549516, 0.2709077028327025, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fl
    - primitive_poses:
        - orientation: [0, 0, 0.4479837781958444, 0.8940416849752457]
          position: [0.06215650215537252, 0.8695287717794555, 0.82]
      id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [0.642258994739188, 0.8105279404459527, 0.35]
          orientation: [0, 0, 0.4479837781958444, 0.8940416849752457]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_bottom
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4479837781958444, 0.8940416849752457]
          position: [0.642258994739188, 0.8105279404459527, 0.85]
    - primitive_poses:
        - position: [0.642258994739188, 0.8105279404459527, 0.6]
          orientation: [0, 0, 0.4479837781958444, 0.8940416849752457]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.642258994739188, 0.8105279404459527, 1.1]
          orientation: [0, 0, 0.4479837781958444, 0.8940416849752457]
    - primitive_poses:
        - position: [0.642258994739188, 0.8105279404459527, 1.35]
          orientation: [0, 0, 0.4479837781958444, 0.8940416849752457]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.642258994739188, 0.8105279404459527, 1.6]
          orientation: [0, 0, 0.4479837781958444, 0.8940416849752457]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.4479837781958444, 0.8940416849752457]
          position: [0.642258994739188, 0.8105279404459527, 0.9]
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]