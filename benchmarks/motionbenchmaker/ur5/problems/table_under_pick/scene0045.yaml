world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.3663761157205252, 0.9304668408006492]
          position: [0.654844133152898, 0.6195953854850067, 1.283528442896811]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.825169003608682, 0.5648859313909808]
          position: [0.4066523766990313, 0.8800525961081086, 1.333528442896811]
    - id: Object1
      primitive_poses:
        - position: [1.039090302319688, 0.9272793577391903, 1.333528442896811]
          orientation: [0, 0, 0.7802062491140117, 0.6255223487961441]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.837937897143751, 0.545765591193059]
          position: [0.9649288855872091, 0.5632661945645739, 1.383528442896812]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.1437072377274627, 0.9896202452581206]
          position: [0.4110303660911297, 0.7227053904496243, 1.383528442896812]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.1837819858225021, 0.9829670298067672]
          position: [0.6748176456474438, 0.2585210394784981, 1.383528442896812]
    - primitive_poses:
        - orientation: [0, 0, -0.3241092507000171, 0.9460196581523418]
          position: [0.7723721082455193, 0.8779549460350117, 1.383528442896812]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.366376115720525, 0.9304668408006491]
          position: [0.585957255397332, 1.683850101181985, 0.8335284428968115]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.07242611989584088, 1.070228612691263, 0.8335284428968115]
          orientation: [0, 0, 0.366376115720525, 0.9304668408006491]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [1.745020066990918, 0.4402370589615472, 0.8335284428968115]
          orientation: [0, 0, 0.366376115720525, 0.9304668408006491]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.366376115720525, 0.9304668408006491]
          position: [1.086636691697745, -0.1733844295291747, 0.8335284428968115]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.8362969735475384, 0.755232835826405, 1.183528442896811]
          orientation: [0, 0, 0.366376115720525, 0.9304668408006491]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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