robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.6518009679616529, 0.7583900699272458]
          position: [-0.154192251189188, 1.203983565696501, 0.4400000000000001]
    - primitive_poses:
        - position: [-0.01798391617232542, 0.8798271372541789, 1.44]
          orientation: [0, 0, 0.6518009679616529, 0.7583900699272458]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.02514241501468459, 0.880915503534269, 0.4400000000000001]
          orientation: [0, 0, 0.6518009679616529, 0.7583900699272458]
      id: Can2
    - id: Can3
      primitive_poses:
        - position: [0.3386657197908585, 1.12905025798761, 0.6900000000000001]
          orientation: [0, 0, 0.6518009679616529, 0.7583900699272458]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.188783415383507, 0.8483905754211417, 0.6900000000000001]
          orientation: [0, 0, 0.6518009679616529, 0.7583900699272458]
      id: Can4
    - id: Can5
      primitive_poses:
        - position: [-0.1667377681941133, 1.20589096527498, 0.9400000000000001]
          orientation: [0, 0, 0.6518009679616529, 0.7583900699272458]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6518009679616529, 0.7583900699272458]
          position: [-0.2559755910031311, 0.916010996402869, 0.9400000000000001]
      id: Can6
    - primitive_poses:
        - orientation: [0, 0, 0.6518009679616529, 0.7583900699272458]
          position: [0.2809827600772024, 1.137820279422361, 1.19]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
    - id: Can8
      primitive_poses:
        - position: [0.13237046361682, 0.8569675069559898, 1.19]
          orientation: [0, 0, 0.6518009679616529, 0.7583900699272458]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.3257813537018899, 1.230071687985584, 1.44]
          orientation: [0, 0, 0.6518009679616529, 0.7583900699272458]
      id: Can9
    - primitive_poses:
        - position: [0.6111041040050019, 1.289927537867841, 0.82]
          orientation: [0, 0, 0.6518009679616527, 0.7583900699272458]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_br
      primitive_poses:
        - position: [-0.3775346593371666, 1.440238534196347, 0.82]
          orientation: [0, 0, 0.6518009679616527, 0.7583900699272458]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6518009679616527, 0.7583900699272458]
          position: [0.5209175062078987, 0.6967442798625404, 0.82]
      id: leg_fl
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.4677212571342698, 0.8470552761910457, 0.82]
          orientation: [0, 0, 0.6518009679616527, 0.7583900699272458]
      id: leg_fr
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6518009679616527, 0.7583900699272458]
          position: [0.07169142343536604, 1.068491407029444, 0.35]
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.07169142343536604, 1.068491407029444, 0.85]
          orientation: [0, 0, 0.6518009679616527, 0.7583900699272458]
    - primitive_poses:
        - position: [0.07169142343536604, 1.068491407029444, 0.6]
          orientation: [0, 0, 0.6518009679616527, 0.7583900699272458]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.07169142343536604, 1.068491407029444, 1.1]
          orientation: [0, 0, 0.6518009679616527, 0.7583900699272458]
    - primitive_poses:
        - orientation: [0, 0, 0.6518009679616527, 0.7583900699272458]
          position: [0.07169142343536604, 1.068491407029444, 1.35]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.6518009679616527, 0.7583900699272458]
          position: [0.07169142343536604, 1.068491407029444, 1.6]
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.07169142343536604, 1.068491407029444, 0.9]
          orientation: [0, 0, 0.6518009679616527, 0.7583900699272458]
name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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