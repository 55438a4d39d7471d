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
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.8433638605117513, 0.5373429061434755]
          position: [-0.8479522352786065, 0.8397202176745387, 0.4400000000000001]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.529213013928305, 0.6573133863641486, 1.44]
          orientation: [0, 0, 0.8433638605117513, 0.5373429061434755]
      id: Can10
    - id: Can2
      primitive_poses:
        - position: [-0.4121353395408327, 0.7118929681079755, 0.4400000000000001]
          orientation: [0, 0, 0.8433638605117513, 0.5373429061434755]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.8433638605117513, 0.5373429061434755]
          position: [-0.1915740074558396, 1.145712366286557, 0.6900000000000001]
    - primitive_poses:
        - position: [-0.1628844923302229, 0.8280893912195818, 0.6900000000000001]
          orientation: [0, 0, 0.8433638605117513, 0.5373429061434755]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - primitive_poses:
        - position: [-0.6147010776171855, 0.9484578629431912, 0.9400000000000001]
          orientation: [0, 0, 0.8433638605117513, 0.5373429061434755]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8433638605117513, 0.5373429061434755]
          position: [-0.5108636259583885, 0.665867552868505, 0.9400000000000001]
      id: Can6
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.08119562251501536, 1.197168855451958, 1.19]
          orientation: [0, 0, 0.8433638605117513, 0.5373429061434755]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.009291969152533136, 0.8996915623241554, 1.19]
          orientation: [0, 0, 0.8433638605117513, 0.5373429061434755]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.7644386961008525, 0.8786527815652702, 1.44]
          orientation: [0, 0, 0.8433638605117513, 0.5373429061434755]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.08132861155056162, 1.417771877976073, 0.82]
          orientation: [0, 0, 0.8433638605117511, 0.5373429061434755]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.9876797870380917, 0.9952466755415053, 0.82]
          orientation: [0, 0, 0.8433638605117511, 0.5373429061434755]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.1721865099101793, 0.8739611726835553, 0.82]
          orientation: [0, 0, 0.8433638605117511, 0.5373429061434755]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.7341646655773506, 0.4514359702489871, 0.82]
          orientation: [0, 0, 0.8433638605117511, 0.5373429061434755]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4077466385639562, 0.9346039241125301, 0.35]
          orientation: [0, 0, 0.8433638605117511, 0.5373429061434755]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4077466385639562, 0.9346039241125301, 0.85]
          orientation: [0, 0, 0.8433638605117511, 0.5373429061434755]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4077466385639562, 0.9346039241125301, 0.6]
          orientation: [0, 0, 0.8433638605117511, 0.5373429061434755]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4077466385639562, 0.9346039241125301, 1.1]
          orientation: [0, 0, 0.8433638605117511, 0.5373429061434755]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4077466385639562, 0.9346039241125301, 1.35]
          orientation: [0, 0, 0.8433638605117511, 0.5373429061434755]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4077466385639562, 0.9346039241125301, 1.6]
          orientation: [0, 0, 0.8433638605117511, 0.5373429061434755]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.4077466385639562, 0.9346039241125301, 0.9]
          orientation: [0, 0, 0.8433638605117511, 0.5373429061434755]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]