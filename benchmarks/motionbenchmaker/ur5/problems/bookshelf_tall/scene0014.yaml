name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.8184056761900893, 0.4742287357249082, 1.38]
          orientation: [0, 0, 0.286244623996593, 0.9581565713561898]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6224044941555296, 0.408384329290957, 1.38]
          orientation: [0, 0, 0.286244623996593, 0.9581565713561898]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2879110001380079, 0.5536430328455069, 1.38]
          orientation: [0, 0, 0.286244623996593, 0.9581565713561898]
      id: Can3
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.286244623996593, 0.9581565713561898]
          position: [0.645722257565589, 0.7374491715247165, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.5188119428632602, 0.5662899157911794, 0.7799999999999999]
          orientation: [0, 0, 0.286244623996593, 0.9581565713561898]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitive_poses:
        - position: [0.6271093634976467, 0.03660473387452387, 0.7799999999999999]
          orientation: [0, 0, 0.286244623996593, 0.9581565713561898]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - id: Can7
      primitive_poses:
        - position: [0.6955980574830356, 0.6614237494274051, 1.08]
          orientation: [0, 0, 0.286244623996593, 0.9581565713561898]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7477404674447419, 0.2173353578647055, 1.08]
          orientation: [0, 0, 0.286244623996593, 0.9581565713561898]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6089977682731176, 0.06421214416327223, 1.08]
          orientation: [0, 0, 0.286244623996593, 0.9581565713561898]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9141079123012078, 0.5106543093571861, 0.6999999999999998]
          orientation: [0, 0, 0.2862446239965929, 0.9581565713561898]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9141079123012078, 0.5106543093571861, 1]
          orientation: [0, 0, 0.2862446239965929, 0.9581565713561898]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9141079123012078, 0.5106543093571861, 1.3]
          orientation: [0, 0, 0.2862446239965929, 0.9581565713561898]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9141079123012078, 0.5106543093571861, 1.6]
          orientation: [0, 0, 0.2862446239965929, 0.9581565713561898]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.188375079798925, 0.09259029412413691, 0.82]
          orientation: [0, 0, 0.2862446239965929, 0.9581565713561898]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.6398407448034907, 0.9287183245902353, 0.82]
          orientation: [0, 0, 0.2862446239965929, 0.9581565713561898]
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
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]