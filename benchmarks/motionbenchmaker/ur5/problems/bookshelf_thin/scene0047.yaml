world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.6515518918335071, 0.9697393290038674, 0.4400000000000001]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
          position: [0.3979608001721641, 0.8043734861155974, 1.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
    - primitive_poses:
        - position: [0.4237892075832271, 0.7744817431033513, 0.4400000000000001]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitive_poses:
        - position: [0.914919925528608, 0.6649381286990218, 0.6900000000000001]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitive_poses:
        - position: [0.7001351552865719, 0.4546609380588307, 0.6900000000000001]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
          position: [0.655448049690605, 0.9652302260016579, 0.9400000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
          position: [0.3939958912915043, 0.8089621560804708, 0.9400000000000001]
      id: Can6
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
          position: [0.873706896068825, 0.7126348087831488, 1.19]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7875797205682121, 0.3534595580582662, 1.19]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6719418935764017, 0.9461415638603302, 1.44]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
    - primitive_poses:
        - position: [1.298590842747828, 0.5268092718712871, 0.82]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
          position: [0.6447852421985362, 1.283471836486704, 0.82]
      id: leg_br
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
      primitive_poses:
        - position: [0.8445933039785779, 0.1345259115417119, 0.82]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
    - primitive_poses:
        - position: [0.1907877034292859, 0.8911884761571287, 0.82]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fr
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.7446892730885569, 0.7089988740142079, 0.35]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
      id: shelf_bottom
    - primitive_poses:
        - position: [0.7446892730885569, 0.7089988740142079, 0.85]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7446892730885569, 0.7089988740142079, 0.6]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
    - primitive_poses:
        - orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
          position: [0.7446892730885569, 0.7089988740142079, 1.1]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
          position: [0.7446892730885569, 0.7089988740142079, 1.35]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7446892730885569, 0.7089988740142079, 1.6]
          orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.3488104323157374, 0.9371933003962994]
          position: [0.7446892730885569, 0.7089988740142079, 0.9]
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
name: ""
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]