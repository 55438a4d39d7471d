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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.1121665992289128, 0.9936894152688861]
          position: [0.911016002859134, 0.1678230228089344, 1.348024832751145]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, -0.07807600400195304, 0.9969474096456078]
          position: [0.804350461121725, 0.4070515176497914, 1.398024832751145]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - position: [1.410642345615716, 0.2518758187010455, 1.398024832751145]
          orientation: [0, 0, -0.4871582118632013, 0.8733137332106078]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2022244313269996, 0.9793392054719712]
          position: [1.098377389818454, 0.06052486314897787, 1.448024832751145]
      id: Object2
    - primitive_poses:
        - position: [0.6164701712746998, 0.2600126199548521, 1.448024832751145]
          orientation: [0, 0, -0.2974029862689001, 0.9547520430762851]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.7748074109988787, -0.0613766002665152, 1.448024832751145]
          orientation: [0, 0, 0.489575402846219, 0.8719609652547312]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.02710277017998575, 0.9996326524521751]
          position: [1.079264848466375, 0.4641845130973977, 1.448024832751145]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.366437080538055, 1.099212878742534, 0.8980248327511451]
          orientation: [0, 0, 0.1121665992289127, 0.993689415268886]
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.1121665992289127, 0.993689415268886]
          position: [0.4890835033066979, 0.8985871064216737, 0.8980248327511451]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [1.74539687269968, -0.5580105449166961, 0.8980248327511451]
          orientation: [0, 0, 0.1121665992289127, 0.993689415268886]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.1121665992289127, 0.993689415268886]
          position: [0.8680432954683223, -0.7586363172375562, 0.8980248327511451]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [1.117240188003189, 0.1702882807524887, 1.248024832751145]
          orientation: [0, 0, 0.1121665992289127, 0.993689415268886]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]