robot_model_name: ur5_robotiq85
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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.8336581380958227, 0.5522808242068584]
          position: [-0.1259186921410849, 1.012217843601188, 1.38]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.8336581380958227, 0.5522808242068584]
          position: [-0.145530588073101, 0.786716061525224, 1.38]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.8336581380958227, 0.5522808242068584]
          position: [-0.2995434285934012, 0.5042952415699425, 1.38]
    - primitive_poses:
        - position: [0.06117552348967314, 1.091452575017031, 0.7799999999999999]
          orientation: [0, 0, 0.8336581380958227, 0.5522808242068584]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitive_poses:
        - position: [0.01419610693480591, 0.8543605995256337, 0.7799999999999999]
          orientation: [0, 0, 0.8336581380958227, 0.5522808242068584]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.8336581380958227, 0.5522808242068584]
          position: [-0.4759857020223369, 0.4295716265270627, 0.7799999999999999]
    - primitive_poses:
        - position: [-0.06460394343453429, 1.038184748185676, 1.08]
          orientation: [0, 0, 0.8336581380958227, 0.5522808242068584]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.8336581380958227, 0.5522808242068584]
          position: [-0.2433590541764589, 0.7452855330057251, 1.08]
    - primitive_poses:
        - position: [-0.08375133698250141, 0.5956835742493284, 1.08]
          orientation: [0, 0, 0.8336581380958227, 0.5522808242068584]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.302391952909742, 1.046079160086122, 0.6999999999999998]
          orientation: [0, 0, 0.8336581380958222, 0.5522808242068585]
    - primitive_poses:
        - orientation: [0, 0, 0.8336581380958222, 0.5522808242068585]
          position: [-0.302391952909742, 1.046079160086122, 1]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [-0.302391952909742, 1.046079160086122, 1.3]
          orientation: [0, 0, 0.8336581380958222, 0.5522808242068585]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.8336581380958222, 0.5522808242068585]
          position: [-0.302391952909742, 1.046079160086122, 1.6]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.8336581380958222, 0.5522808242068585]
          position: [0.1580214507045738, 1.241065051299515, 0.82]
      id: side_left
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.8336581380958222, 0.5522808242068585]
          position: [-0.7628053565240578, 0.8510932688727292, 0.82]
      id: side_right