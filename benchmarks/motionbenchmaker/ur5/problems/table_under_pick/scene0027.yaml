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
world:
  collision_objects:
    - primitive_poses:
        - position: [-0.3837013464689456, 0.790648512401422, 1.335772632416126]
          orientation: [0, 0, 0.8656243589256341, 0.5006939876157751]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.734641437961578, 0.6784555679112269]
          position: [-0.7333737319981639, 0.4778227068428022, 1.385772632416126]
    - primitive_poses:
        - orientation: [0, 0, 0.9988640803916701, 0.04765027705379526]
          position: [-0.6744822004015435, 1.279166464584776, 1.385772632416126]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.6251829076518387, 0.7804782713054814]
          position: [-0.2014008868843474, 1.029143427857827, 1.435772632416126]
    - primitive_poses:
        - position: [-0.580363066262552, 0.5344473204485931, 1.435772632416126]
          orientation: [-0, -0, -0.9859774718745148, 0.1668784736146049]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - position: [-0.0327918842841145, 0.6452300561484258, 1.435772632416126]
          orientation: [-0, -0, -0.9975478538701215, 0.0699877077715432]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9366546787541531, 0.3502542116348562]
          position: [-0.5640593439159386, 0.850173824442182, 1.435772632416126]
    - primitive_poses:
        - position: [-1.434195981534456, 0.9091499107541022, 0.8857726324161256]
          orientation: [0, 0, 0.8656243589256336, 0.5006939876157752]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitive_poses:
        - position: [-0.9854460261567115, 0.129006669068018, 0.8857726324161256]
          orientation: [0, 0, 0.8656243589256336, 0.5006939876157752]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.03940791942814689, 1.75678871535651, 0.8857726324161256]
          orientation: [0, 0, 0.8656243589256336, 0.5006939876157752]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.4881578748058919, 0.9766454736704252, 0.8857726324161256]
          orientation: [0, 0, 0.8656243589256336, 0.5006939876157752]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-0.4730190533642822, 0.9428976922122636, 1.235772632416126]
          orientation: [0, 0, 0.8656243589256336, 0.5006939876157752]
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""