robot_model_name: ur5_robotiq85
name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [-1.238238239515215, -0.2036025567170364, 0.4400000000000001]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.8698943363985048, 0.0072532435147558, 1.44]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
          position: [-0.8696551679607016, 0.008131518870133428, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
          position: [-1.080547221566135, 0.3754710706447208, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - position: [-0.79686431625409, 0.2754343943586444, 0.6900000000000001]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-1.217624574103892, -0.1279049668466326, 0.9400000000000001]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
          position: [-0.8659945702465878, 0.02157398137810312, 0.9400000000000001]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.018582582739999, 0.6030178811092086, 1.19]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
          position: [-0.7890550827059178, 0.3041114950360935, 1.19]
    - primitive_poses:
        - position: [-1.229591731787509, -0.1718508142334486, 1.44]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-1.18439065878954, 0.755322257596365, 0.82]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.447138701443187, -0.2095422230855997, 0.82]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
    - primitive_poses:
        - position: [-0.605471970380361, 0.5976734320041766, 0.82]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
      id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
          position: [-0.8682200130340081, -0.367191048677788, 0.82]
    - primitive_poses:
        - position: [-1.026305335911774, 0.1940656044592884, 0.35]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
          position: [-1.026305335911774, 0.1940656044592884, 0.85]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-1.026305335911774, 0.1940656044592884, 0.6]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
          position: [-1.026305335911774, 0.1940656044592884, 1.1]
    - primitive_poses:
        - position: [-1.026305335911774, 0.1940656044592884, 1.35]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-1.026305335911774, 0.1940656044592884, 1.6]
          orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.9911771992640782, 0.1325434255593906]
          position: [-1.026305335911774, 0.1940656044592884, 0.9]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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