name: ""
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.7801501862342386, 0.6255922689089779]
          position: [-0.06253204528374018, 0.7631557128095279, 1.266958765946779]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.9938182127767582, 0.1110196376917629]
          position: [-0.4765973227747792, 0.634639889823416, 1.316958765946779]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, 0.7056975864795402, 0.7085131730863949]
          position: [-0.1904177559115932, 1.30030021059948, 1.316958765946779]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - id: Object2
      primitive_poses:
        - position: [0.1093625049865811, 1.05243743471287, 1.366958765946779]
          orientation: [0, 0, 0.9987522044585541, 0.04994030525716266]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [-0.1794732521294885, 0.5629894657413522, 1.366958765946779]
          orientation: [0, 0, 0.5156707577265389, 0.8567868285785777]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6088001835447298, 0.7933236013859057]
          position: [0.1703114536918148, 0.6729826521786721, 1.366958765946779]
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [-0.3287538802917228, 0.851778439007336, 1.366958765946779]
          orientation: [-0, -0, -0.9994197799931364, 0.0340602900526536]
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.7801501862342386, 0.6255922689089779]
          position: [-1.080386548588018, 1.216456224759823, 0.8169587659467787]
    - primitive_poses:
        - orientation: [0, 0, 0.7801501862342386, 0.6255922689089779]
          position: [-0.8848447850416473, 0.3379555595869527, 0.8169587659467787]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.5790035967385142, 1.585812889236301, 0.8169587659467787]
          orientation: [0, 0, 0.7801501862342386, 0.6255922689089779]
    - id: table_leg_right_front
      primitive_poses:
        - position: [0.7745453602848852, 0.7073122240634309, 0.8169587659467787]
          orientation: [0, 0, 0.7801501862342386, 0.6255922689089779]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.1529205941515665, 0.9618842244116266, 1.166958765946779]
          orientation: [0, 0, 0.7801501862342386, 0.6255922689089779]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]