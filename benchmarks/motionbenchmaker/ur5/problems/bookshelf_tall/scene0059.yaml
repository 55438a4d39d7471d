robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
          position: [-0.7858371781048119, 0.7918199744099503, 1.38]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitive_poses:
        - position: [-0.464721840201722, 0.7318925174683044, 1.38]
          orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.2178119648933294, 0.6338582746689504, 1.38]
          orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
    - id: Can4
      primitive_poses:
        - position: [-0.06659735404768213, 1.161171730969703, 0.7799999999999999]
          orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - position: [-0.242294696287731, 0.8461156924974389, 0.7799999999999999]
          orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
    - primitive_poses:
        - orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
          position: [-0.5113996581908102, 0.4830919703060025, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
          position: [-0.1554610512203929, 1.11553749111353, 1.08]
      id: Can7
    - id: Can8
      primitive_poses:
        - position: [-0.4854346520074422, 0.7212558519669701, 1.08]
          orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
          position: [-0.1219049099120492, 0.6831094952479083, 1.08]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.4930827260398217, 1.054573410245455, 0.6999999999999998]
          orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.4930827260398217, 1.054573410245455, 1]
          orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
    - primitive_poses:
        - position: [-0.4930827260398217, 1.054573410245455, 1.3]
          orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
          position: [-0.4930827260398217, 1.054573410245455, 1.6]
      id: shelf_top
    - primitive_poses:
        - orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
          position: [-0.04830232989398549, 1.282981814653772, 0.82]
      id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.8534684554266293, 0.5211445054797026]
          position: [-0.9378631221856581, 0.8261650058371391, 0.82]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_right
robot_model_name: ur5_robotiq85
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