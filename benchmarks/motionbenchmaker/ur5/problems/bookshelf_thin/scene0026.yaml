world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [-1.085530280677639, 0.354015561405507, 0.4400000000000001]
          orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.8386564226896172, 0.1829759058909212, 1.44]
          orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
    - primitive_poses:
        - orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
          position: [-0.6999676979252079, 0.4048586985107857, 0.4400000000000001]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
          position: [-0.701836373487856, 0.9678727857985868, 0.6900000000000001]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
          position: [-0.4328368099472178, 0.8322312013603544, 0.6900000000000001]
    - id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
          position: [-1.097224392094109, 0.3353065992840234, 0.9400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
          position: [-0.8110712662640541, 0.2271083438591621, 0.9400000000000001]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.8068238328316947, 0.7999073602829474, 1.19]
          orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
          position: [-0.444570275889016, 0.8134592774372039, 1.19]
    - primitive_poses:
        - position: [-0.9809276247701787, 0.5213653546033898, 1.44]
          orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
          position: [-0.7916337423048443, 1.201545212453873, 0.82]
    - primitive_poses:
        - orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
          position: [-1.321665603818497, 0.3535674852815298, 0.82]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.2828471060014387, 0.8835260955456812, 0.82]
          orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
    - primitive_poses:
        - orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
          position: [-0.8128789675150909, 0.03554836837333822, 0.82]
      id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [-0.8022563549099677, 0.6185467904136054, 0.35]
          orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
          position: [-0.8022563549099677, 0.6185467904136054, 0.85]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.8022563549099677, 0.6185467904136054, 0.6]
          orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
    - primitive_poses:
        - orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
          position: [-0.8022563549099677, 0.6185467904136054, 1.1]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.8022563549099677, 0.6185467904136054, 1.35]
          orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.8022563549099677, 0.6185467904136054, 1.6]
          orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.9612433945604888, 0.2757011723113063]
          position: [-0.8022563549099677, 0.6185467904136054, 0.9]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
name: ""