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
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.9410690161280507, 0.3382145870357798]
          position: [-0.6883238724904589, 0.7159119027326223, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.5871134099307268, 0.5243462467810315, 1.38]
          orientation: [0, 0, 0.9410690161280507, 0.3382145870357798]
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.9410690161280507, 0.3382145870357798]
          position: [-0.3614557046580997, 0.4835526141598402, 1.38]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.9410690161280507, 0.3382145870357798]
          position: [-0.6255009338611733, 0.7920240074463525, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9410690161280507, 0.3382145870357798]
          position: [-0.7162117201464006, 0.3679392986202122, 0.7799999999999999]
    - primitive_poses:
        - position: [-0.2560068327301081, 0.6113074718160317, 0.7799999999999999]
          orientation: [0, 0, 0.9410690161280507, 0.3382145870357798]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
    - primitive_poses:
        - orientation: [0, 0, 0.9410690161280507, 0.3382145870357798]
          position: [-0.7902597557693639, 0.5924131490688789, 1.08]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
    - primitive_poses:
        - position: [-0.4750236166195498, 0.6601468042204712, 1.08]
          orientation: [0, 0, 0.9410690161280507, 0.3382145870357798]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.4134798264584693, 0.4205236395129309, 1.08]
          orientation: [0, 0, 0.9410690161280507, 0.3382145870357798]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.7457223929803689, 0.8034644321743646, 0.6999999999999998]
          orientation: [0, 0, 0.9410690161280506, 0.3382145870357797]
    - primitive_poses:
        - position: [-0.7457223929803689, 0.8034644321743646, 1]
          orientation: [0, 0, 0.9410690161280506, 0.3382145870357797]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.9410690161280506, 0.3382145870357797]
          position: [-0.7457223929803689, 0.8034644321743646, 1.3]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9410690161280506, 0.3382145870357797]
          position: [-0.7457223929803689, 0.8034644321743646, 1.6]
      id: shelf_top
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.9410690161280506, 0.3382145870357797]
          position: [-0.4274391243184528, 1.189075325290582, 0.82]
      id: side_left
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.9410690161280506, 0.3382145870357797]
          position: [-1.064005661642285, 0.4178535390581476, 0.82]