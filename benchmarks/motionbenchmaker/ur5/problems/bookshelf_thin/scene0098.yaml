robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.7157468878902401, 0.6983597872697399]
          position: [-0.3651933213542206, 1.107755824447391, 0.4400000000000001]
      id: Can1
    - id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.7157468878902401, 0.6983597872697399]
          position: [-0.4635584895675439, 0.8052458467282433, 1.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [-0.2870262436996108, 0.8095875955801043, 0.4400000000000001]
          orientation: [0, 0, 0.7157468878902401, 0.6983597872697399]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.03556153677354601, 1.115863002913306, 0.6900000000000001]
          orientation: [0, 0, 0.7157468878902401, 0.6983597872697399]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - position: [0.1569422938169079, 0.8205068464996603, 0.6900000000000001]
          orientation: [0, 0, 0.7157468878902401, 0.6983597872697399]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.1901245611191235, 1.11206157938191, 0.9400000000000001]
          orientation: [0, 0, 0.7157468878902401, 0.6983597872697399]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      primitive_poses:
        - position: [-0.3637598756619392, 0.8077003587365827, 0.9400000000000001]
          orientation: [0, 0, 0.7157468878902401, 0.6983597872697399]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.7157468878902401, 0.6983597872697399]
          position: [0.2748107295642213, 1.1234965002633, 1.19]
    - primitive_poses:
        - orientation: [0, 0, 0.7157468878902401, 0.6983597872697399]
          position: [0.1188784897238171, 0.8195706805493201, 1.19]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.1822389232078903, 1.112255523888642, 1.44]
          orientation: [0, 0, 0.7157468878902401, 0.6983597872697399]
      id: Can9
    - id: leg_bl
      primitive_poses:
        - position: [0.3764687712421912, 1.326057224784984, 0.82]
          orientation: [0, 0, 0.71574688789024, 0.6983597872697399]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.71574688789024, 0.6983597872697399]
          position: [-0.6232289174898216, 1.301470009735857, 0.82]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.71574688789024, 0.6983597872697399]
          position: [0.3912211002716676, 0.7262386115457766, 0.82]
    - primitive_poses:
        - position: [-0.6084765884603451, 0.7016513964966491, 0.82]
          orientation: [0, 0, 0.71574688789024, 0.6983597872697399]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.71574688789024, 0.6983597872697399]
          position: [-0.1160039086090769, 1.013854310640817, 0.35]
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.71574688789024, 0.6983597872697399]
          position: [-0.1160039086090769, 1.013854310640817, 0.85]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.1160039086090769, 1.013854310640817, 0.6]
          orientation: [0, 0, 0.71574688789024, 0.6983597872697399]
      id: shelf_middle_bottom
    - primitive_poses:
        - orientation: [0, 0, 0.71574688789024, 0.6983597872697399]
          position: [-0.1160039086090769, 1.013854310640817, 1.1]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_top
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.71574688789024, 0.6983597872697399]
          position: [-0.1160039086090769, 1.013854310640817, 1.35]
      id: shelf_top
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.1160039086090769, 1.013854310640817, 1.6]
          orientation: [0, 0, 0.71574688789024, 0.6983597872697399]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.71574688789024, 0.6983597872697399]
          position: [-0.1160039086090769, 1.013854310640817, 0.9]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: ur5_robotiq85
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
name: ""