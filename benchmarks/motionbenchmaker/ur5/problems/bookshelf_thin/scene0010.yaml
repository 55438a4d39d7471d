robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
          position: [-1.180181043623199, 0.378821654222191, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
          position: [-0.9689036678700579, 0.15550278259522, 1.44]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
          position: [-0.8515325931238603, 0.3297097544579549, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
          position: [-0.8111487121174265, 0.9265546040148166, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.5175460912331104, 0.8254262439186606, 0.6900000000000001]
          orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
      id: Can4
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - position: [-1.084871104279698, 0.5202845824381584, 0.9400000000000001]
          orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
          position: [-0.8751135361918334, 0.2947099498261733, 0.9400000000000001]
    - primitive_poses:
        - position: [-0.8496152614462904, 0.8694609709277854, 1.19]
          orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
          position: [-0.6611796296893963, 0.6122394443046452, 1.19]
    - primitive_poses:
        - position: [-1.05669768861391, 0.5621007236022407, 1.44]
          orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
    - primitive_poses:
        - position: [-0.8833267994835979, 1.177361876988741, 0.82]
          orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
          position: [-1.442084414876756, 0.3480308651242672, 0.82]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
          position: [-0.3857281923649137, 0.8421073077528458, 0.82]
    - primitive_poses:
        - position: [-0.944485807758072, 0.01277629588837212, 0.82]
          orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
      id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
          position: [-0.9139063036208349, 0.5950690864385564, 0.35]
    - primitive_poses:
        - position: [-0.9139063036208349, 0.5950690864385564, 0.85]
          orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
          position: [-0.9139063036208349, 0.5950690864385564, 0.6]
    - primitive_poses:
        - position: [-0.9139063036208349, 0.5950690864385564, 1.1]
          orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.9139063036208349, 0.5950690864385564, 1.35]
          orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
    - primitive_poses:
        - position: [-0.9139063036208349, 0.5950690864385564, 1.6]
          orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.9563814646532193, 0.2921206840806779]
          position: [-0.9139063036208349, 0.5950690864385564, 0.9]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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