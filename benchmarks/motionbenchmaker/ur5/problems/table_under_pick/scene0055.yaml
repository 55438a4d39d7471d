name: ""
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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.7183983780217648, 0.3142927677200231, 1.356800427217641]
          orientation: [0, 0, 0.1470771143457377, 0.9891250287176698]
    - id: Cube
      primitive_poses:
        - position: [0.5651388686234784, 0.5950363829983139, 1.406800427217641]
          orientation: [0, 0, -0.01341106766743255, 0.9999100675880906]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1059760066698463, 0.9943686871630225]
          position: [1.137792831713138, 0.3993772862176444, 1.406800427217641]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.9336853039215063, 0.2262649703976294, 1.456800427217641]
          orientation: [0, 0, -0.3457499032668508, 0.9383267045069983]
    - id: Object3
      primitive_poses:
        - position: [0.4990306759158584, 0.5296881511893137, 1.456800427217641]
          orientation: [0, 0, 0.6240957448551834, 0.7813478746714899]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.320728830951898, 0.947171060049994]
          position: [0.6400692959129994, 0.06162182250561771, 1.456800427217641]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.342178558314292, 0.9396349473226041]
          position: [0.8024804343693768, 0.6209895581747304, 1.456800427217641]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [1.105717285979892, 1.320673940502003, 0.906800427217641]
          orientation: [0, 0, 0.1470771143457377, 0.9891250287176697]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.2446543055955768, 1.058814161590311, 0.906800427217641]
          orientation: [0, 0, 0.1470771143457377, 0.9891250287176697]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.600341312813088, -0.3057783557794818, 0.906800427217641]
          orientation: [0, 0, 0.1470771143457377, 0.9891250287176697]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.7392783324287721, -0.5676381346911736, 0.906800427217641]
          orientation: [0, 0, 0.1470771143457377, 0.9891250287176697]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.9224978092043323, 0.3765179029054147, 1.256800427217641]
          orientation: [0, 0, 0.1470771143457377, 0.9891250287176697]