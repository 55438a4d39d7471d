world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.714587051201135, 0.6931017157163235, 1.38]
          orientation: [0, 0, 0.9826822386123019, 0.1852987261583716]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.9826822386123019, 0.1852987261583716]
          position: [-0.7320492807233175, 0.0992652795344201, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, 0.9826822386123019, 0.1852987261583716]
          position: [-0.5128246011850446, 0.1107163619798701, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [-0.9266164446600631, 0.1508717041273148, 0.7799999999999999]
          orientation: [0, 0, 0.9826822386123019, 0.1852987261583716]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.9826822386123019, 0.1852987261583716]
          position: [-0.5252255530930042, 0.6281826640554037, 0.7799999999999999]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.323339886987127, 0.5952920950863243, 0.7799999999999999]
          orientation: [0, 0, 0.9826822386123019, 0.1852987261583716]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.9826822386123019, 0.1852987261583716]
          position: [-0.818064301123243, 0.4284758093306972, 1.08]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.5521986396635886, 0.5592034682695493, 1.08]
          orientation: [0, 0, 0.9826822386123019, 0.1852987261583716]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.4410367572845922, 0.2943018677207639, 1.08]
          orientation: [0, 0, 0.9826822386123019, 0.1852987261583716]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9826822386123019, 0.1852987261583715]
          position: [-0.8903864772529513, 0.5181136775509179, 0.6999999999999998]
    - primitive_poses:
        - position: [-0.8903864772529513, 0.5181136775509179, 1]
          orientation: [0, 0, 0.9826822386123019, 0.1852987261583715]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_bottom
    - primitive_poses:
        - orientation: [0, 0, 0.9826822386123019, 0.1852987261583715]
          position: [-0.8903864772529513, 0.5181136775509179, 1.3]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9826822386123019, 0.1852987261583715]
          position: [-0.8903864772529513, 0.5181136775509179, 1.6]
    - primitive_poses:
        - position: [-0.7082967102196348, 0.9837780596350028, 0.82]
          orientation: [0, 0, 0.9826822386123019, 0.1852987261583715]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitive_poses:
        - position: [-1.072476244286268, 0.05244929546683291, 0.82]
          orientation: [0, 0, 0.9826822386123019, 0.1852987261583715]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]