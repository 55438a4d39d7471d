robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5034370059521468, 0.86403193288092]
          position: [0.2982647151126772, 0.8625789069831733, 1.38]
    - primitive_poses:
        - position: [0.09509717437568127, 0.7478422416268916, 1.38]
          orientation: [0, 0, 0.5034370059521468, 0.86403193288092]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.5034370059521468, 0.86403193288092]
          position: [0.6283791639593292, 0.2156837561432091, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - position: [0.3964078620529569, 0.806951074603396, 0.7799999999999999]
          orientation: [0, 0, 0.5034370059521468, 0.86403193288092]
    - id: Can5
      primitive_poses:
        - position: [0.5223227880769842, 0.5056894722462134, 0.7799999999999999]
          orientation: [0, 0, 0.5034370059521468, 0.86403193288092]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.4245271689117572, 0.3312276831959035, 0.7799999999999999]
          orientation: [0, 0, 0.5034370059521468, 0.86403193288092]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.5034370059521468, 0.86403193288092]
          position: [0.4680487751695194, 0.7663447884731239, 1.08]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.1346685639081378, 0.7254130584126439, 1.08]
          orientation: [0, 0, 0.5034370059521468, 0.86403193288092]
      id: Can8
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3823741455057465, 0.3551201442941527, 1.08]
          orientation: [0, 0, 0.5034370059521468, 0.86403193288092]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.5932896133343427, 0.8103042236072335, 0.6999999999999998]
          orientation: [0, 0, 0.5034370059521466, 0.8640319328809198]
    - primitive_poses:
        - orientation: [0, 0, 0.5034370059521466, 0.8640319328809198]
          position: [0.5932896133343427, 0.8103042236072335, 1]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.5034370059521466, 0.8640319328809198]
          position: [0.5932896133343427, 0.8103042236072335, 1.3]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5034370059521466, 0.8640319328809198]
          position: [0.5932896133343427, 0.8103042236072335, 1.6]
      id: shelf_top
    - primitive_poses:
        - position: [1.028275262670959, 0.5637530425692951, 0.82]
          orientation: [0, 0, 0.5034370059521466, 0.8640319328809198]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.5034370059521466, 0.8640319328809198]
          position: [0.1583039639977263, 1.056855404645172, 0.82]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_right
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""