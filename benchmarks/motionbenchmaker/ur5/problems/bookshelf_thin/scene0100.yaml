name: ""
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4666656629778721, 0.8844338070186052]
          position: [0.5310971352750302, 0.9055354910956341, 0.4400000000000001]
      id: Can1
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4666656629778721, 0.8844338070186052]
          position: [0.05256749702893154, 0.8693188924463612, 1.44]
    - primitive_poses:
        - orientation: [0, 0, 0.4666656629778721, 0.8844338070186052]
          position: [0.1597558671835561, 0.7960247725512892, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8050670684416416, 0.7181981419019523, 0.6900000000000001]
          orientation: [0, 0, 0.4666656629778721, 0.8844338070186052]
      id: Can3
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5134183837111916, 0.5541945921746629, 0.6900000000000001]
          orientation: [0, 0, 0.4666656629778721, 0.8844338070186052]
    - primitive_poses:
        - position: [0.3561222678804711, 1.025181203507727, 0.9400000000000001]
          orientation: [0, 0, 0.4666656629778721, 0.8844338070186052]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2774554569258917, 0.7155432069697703, 0.9400000000000001]
          orientation: [0, 0, 0.4666656629778721, 0.8844338070186052]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7208956252971487, 0.7757535636018459, 1.19]
          orientation: [0, 0, 0.4666656629778721, 0.8844338070186052]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7734076701421301, 0.3764170412741814, 1.19]
          orientation: [0, 0, 0.4666656629778721, 0.8844338070186052]
    - primitive_poses:
        - position: [0.2426257212404332, 1.102788778705591, 1.44]
          orientation: [0, 0, 0.4666656629778721, 0.8844338070186052]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.112530026353563, 0.7502449426419153, 0.82]
          orientation: [0, 0, 0.466665662977872, 0.8844338070186051]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2870602485288018, 1.314691260636762, 0.82]
          orientation: [0, 0, 0.466665662977872, 0.8844338070186051]
    - primitive_poses:
        - position: [0.7738622355566551, 0.2549630759470586, 0.82]
          orientation: [0, 0, 0.466665662977872, 0.8844338070186051]
      id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.0516075422681062, 0.8194093939419049, 0.82]
          orientation: [0, 0, 0.466665662977872, 0.8844338070186051]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5304612420427284, 0.7848271682919102, 0.35]
          orientation: [0, 0, 0.466665662977872, 0.8844338070186051]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5304612420427284, 0.7848271682919102, 0.85]
          orientation: [0, 0, 0.466665662977872, 0.8844338070186051]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.466665662977872, 0.8844338070186051]
          position: [0.5304612420427284, 0.7848271682919102, 0.6]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5304612420427284, 0.7848271682919102, 1.1]
          orientation: [0, 0, 0.466665662977872, 0.8844338070186051]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5304612420427284, 0.7848271682919102, 1.35]
          orientation: [0, 0, 0.466665662977872, 0.8844338070186051]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5304612420427284, 0.7848271682919102, 1.6]
          orientation: [0, 0, 0.466665662977872, 0.8844338070186051]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.5304612420427284, 0.7848271682919102, 0.9]
          orientation: [0, 0, 0.466665662977872, 0.8844338070186051]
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