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
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6465955975073111, 0.7628329655200827]
          position: [0.5972506939386326, 1.001888879935886, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - position: [0.3602666781531492, 0.8385060748256778, 1.38]
          orientation: [0, 0, 0.6465955975073111, 0.7628329655200827]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [0.5364479290291473, 0.606508051431363, 1.38]
          orientation: [0, 0, 0.6465955975073111, 0.7628329655200827]
    - primitive_poses:
        - position: [-0.06863084274828418, 1.112473216708232, 0.7799999999999999]
          orientation: [0, 0, 0.6465955975073111, 0.7628329655200827]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6465955975073111, 0.7628329655200827]
          position: [0.6424763348585039, 0.7916389280464056, 0.7799999999999999]
      id: Can5
    - primitive_poses:
        - position: [-0.2130524229381191, 0.7309791394049436, 0.7799999999999999]
          orientation: [0, 0, 0.6465955975073111, 0.7628329655200827]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.01601617558664004, 1.098415709679432, 1.08]
          orientation: [0, 0, 0.6465955975073111, 0.7628329655200827]
      id: Can7
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6465955975073111, 0.7628329655200827]
          position: [0.318754747194106, 0.8454000478529006, 1.08]
      id: Can8
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
      primitive_poses:
        - position: [-0.1833429597720998, 0.7260452268408212, 1.08]
          orientation: [0, 0, 0.6465955975073111, 0.7628329655200827]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.3110885043585504, 1.150782049748757, 0.6999999999999998]
          orientation: [0, 0, 0.6465955975073109, 0.7628329655200827]
      id: shelf_bottom
    - id: shelf_middle_bottom
      primitive_poses:
        - position: [0.3110885043585504, 1.150782049748757, 1]
          orientation: [0, 0, 0.6465955975073109, 0.7628329655200827]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.6465955975073109, 0.7628329655200827]
          position: [0.3110885043585504, 1.150782049748757, 1.3]
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.6465955975073109, 0.7628329655200827]
          position: [0.3110885043585504, 1.150782049748757, 1.6]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.6465955975073109, 0.7628329655200827]
          position: [0.8043329414972821, 1.068867916464593, 0.82]
    - id: side_right
      primitive_poses:
        - position: [-0.1821559327801813, 1.232696183032921, 0.82]
          orientation: [0, 0, 0.6465955975073109, 0.7628329655200827]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]