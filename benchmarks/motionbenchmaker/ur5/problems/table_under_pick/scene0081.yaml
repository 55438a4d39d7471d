robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.9814430597189149, 0.1917538018647211]
          position: [-0.825534007049174, 0.238539772124126, 1.344211427740295]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.9786197390740297, 0.2056779188310654]
          position: [-0.9377191016180413, -0.1453367106009186, 1.394211427740295]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitive_poses:
        - position: [-1.21753111923967, 0.4798386503663776, 1.394211427740295]
          orientation: [0, 0, 0.713351855073436, 0.7008060579527606]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - position: [-1.01401045093952, 0.6442558127128024, 1.444211427740295]
          orientation: [0, 0, 0.7748028931344877, 0.6322028762908537]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9298301468575059, 0.3679889916763126]
          position: [-0.6945735844660924, 0.01008704496788781, 1.444211427740295]
      id: Object3
    - id: Object4
      primitive_poses:
        - position: [-0.5517891305863049, 0.460011966367488, 1.444211427740295]
          orientation: [0, 0, 0.9989598855308376, 0.04559766551278761]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.9748787959321098, 0.2227360169392459]
          position: [-1.005888399862498, 0.2183251936097061, 1.444211427740295]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.9814430597189148, 0.1917538018647211]
          position: [-1.764656808755061, -0.2445672770237597, 0.8942114277402951]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.930841945708295, -0.5833190654504831, 0.8942114277402951]
          orientation: [0, 0, 0.9814430597189148, 0.1917538018647211]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.9814430597189148, 0.1917538018647211]
          position: [-1.124792319504583, 1.330416353175686, 0.8942114277402951]
    - primitive_poses:
        - orientation: [0, 0, 0.9814430597189148, 0.1917538018647211]
          position: [-0.2909774564578174, 0.9916645647489629, 0.8942114277402951]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-1.027817132606439, 0.3735486438626016, 1.244211427740295]
          orientation: [0, 0, 0.9814430597189148, 0.1917538018647211]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]