robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.7750498151889107, 0.6319001376607192]
          position: [-0.523022793359484, 0.93917099701218, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1804270604046122, 0.8796287864164422, 1.38]
          orientation: [0, 0, 0.7750498151889107, 0.6319001376607192]
    - primitive_poses:
        - orientation: [0, 0, 0.7750498151889107, 0.6319001376607192]
          position: [-0.2517651927644968, 0.5865782084543552, 1.38]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.03425251160025961, 1.03967092547908, 0.7799999999999999]
          orientation: [0, 0, 0.7750498151889107, 0.6319001376607192]
    - primitive_poses:
        - orientation: [0, 0, 0.7750498151889107, 0.6319001376607192]
          position: [-0.3409747451507126, 0.7724192319152621, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.7750498151889107, 0.6319001376607192]
          position: [-0.09886226040563689, 0.6180177912971078, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.396570794398955, 0.9651717939597531, 1.08]
          orientation: [0, 0, 0.7750498151889107, 0.6319001376607192]
    - id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.7750498151889107, 0.6319001376607192]
          position: [-0.3719245868823077, 0.7660553898484086, 1.08]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitive_poses:
        - orientation: [0, 0, 0.7750498151889107, 0.6319001376607192]
          position: [-0.1522959709246402, 0.607030862907042, 1.08]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.7750498151889106, 0.6319001376607192]
          position: [-0.1950916882549157, 1.108691561607987, 0.6999999999999998]
    - primitive_poses:
        - orientation: [0, 0, 0.7750498151889106, 0.6319001376607192]
          position: [-0.1950916882549157, 1.108691561607987, 1]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.7750498151889106, 0.6319001376607192]
          position: [-0.1950916882549157, 1.108691561607987, 1.3]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.7750498151889106, 0.6319001376607192]
          position: [-0.1950916882549157, 1.108691561607987, 1.6]
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.7750498151889106, 0.6319001376607192]
          position: [0.2946623966568718, 1.209393777632351, 0.82]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.7750498151889106, 0.6319001376607192]
          position: [-0.6848457731667033, 1.007989345583623, 0.82]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world