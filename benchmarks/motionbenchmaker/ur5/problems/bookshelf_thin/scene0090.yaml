robot_model_name: ur5_robotiq85
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.7100279248297636, 0.7041735197818363]
          position: [-0.3957096574359199, 1.120517013133948, 0.4400000000000001]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitive_poses:
        - position: [-0.5166305634563322, 0.8195055548158399, 1.44]
          orientation: [0, 0, 0.7100279248297636, 0.7041735197818363]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.7100279248297636, 0.7041735197818363]
          position: [-0.5003985849656876, 0.8196399489726821, 0.4400000000000001]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.005087200659439961, 1.123751207644023, 0.6900000000000001]
          orientation: [0, 0, 0.7100279248297636, 0.7041735197818363]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - position: [0.1810200871774966, 0.8252818174579062, 0.6900000000000001]
          orientation: [0, 0, 0.7100279248297636, 0.7041735197818363]
    - id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.7100279248297636, 0.7041735197818363]
          position: [-0.4332470005541947, 1.120206219253745, 0.9400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.3218705985695167, 0.821118087834083, 0.9400000000000001]
          orientation: [0, 0, 0.7100279248297636, 0.7041735197818363]
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.7100279248297636, 0.7041735197818363]
          position: [-0.01560106545291889, 1.123664157134753, 1.19]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitive_poses:
        - position: [0.2394781037329459, 0.8257658259754238, 1.19]
          orientation: [0, 0, 0.7100279248297636, 0.7041735197818363]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.7100279248297636, 0.7041735197818363]
          position: [-0.2440286361048532, 1.121772870082163, 1.44]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.7100279248297633, 0.7041735197818363]
          position: [0.3962121914912229, 1.327080657867862, 0.82]
    - primitive_poses:
        - position: [-0.603753534450312, 1.318801349791743, 0.82]
          orientation: [0, 0, 0.7100279248297633, 0.7041735197818363]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_br
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.7100279248297633, 0.7041735197818363]
          position: [0.4011797763368947, 0.7271012223029413, 0.82]
    - id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.7100279248297633, 0.7041735197818363]
          position: [-0.5987859496046403, 0.7188219142268215, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.7100279248297633, 0.7041735197818363]
          position: [-0.1012868790567087, 1.022951286047342, 0.35]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle
      primitive_poses:
        - position: [-0.1012868790567087, 1.022951286047342, 0.85]
          orientation: [0, 0, 0.7100279248297633, 0.7041735197818363]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.1012868790567087, 1.022951286047342, 0.6]
          orientation: [0, 0, 0.7100279248297633, 0.7041735197818363]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.1012868790567087, 1.022951286047342, 1.1]
          orientation: [0, 0, 0.7100279248297633, 0.7041735197818363]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.1012868790567087, 1.022951286047342, 1.35]
          orientation: [0, 0, 0.7100279248297633, 0.7041735197818363]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.1012868790567087, 1.022951286047342, 1.6]
          orientation: [0, 0, 0.7100279248297633, 0.7041735197818363]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.1012868790567087, 1.022951286047342, 0.9]
          orientation: [0, 0, 0.7100279248297633, 0.7041735197818363]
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
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world