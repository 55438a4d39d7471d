fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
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
    - primitive_poses:
        - orientation: [0, 0, 0.5604314254978445, 0.8282008315103616]
          position: [0.2021763552151546, 1.061387879194466, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can10
      primitive_poses:
        - position: [0.09185068042640485, 0.7824076202696886, 1.44]
          orientation: [0, 0, 0.5604314254978445, 0.8282008315103616]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.5604314254978445, 0.8282008315103616]
          position: [0.02770411627332507, 0.80810172360369, 0.4400000000000001]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.8107447346798391, 0.8176239452375975, 0.6900000000000001]
          orientation: [0, 0, 0.5604314254978445, 0.8282008315103616]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.5604314254978445, 0.8282008315103616]
          position: [0.5383317103559143, 0.6035682721121866, 0.6900000000000001]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.5604314254978445, 0.8282008315103616]
          position: [0.08378357823315363, 1.108810469725043, 0.9400000000000001]
    - primitive_poses:
        - position: [0.1309125304756267, 0.7667612762318874, 0.9400000000000001]
          orientation: [0, 0, 0.5604314254978445, 0.8282008315103616]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6900776991454236, 0.8659574970180171, 1.19]
          orientation: [0, 0, 0.5604314254978445, 0.8282008315103616]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7626934334951025, 0.5136994946547405, 1.19]
          orientation: [0, 0, 0.5604314254978445, 0.8282008315103616]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
      primitive_poses:
        - position: [0.1341152123530853, 1.088649979056198, 1.44]
          orientation: [0, 0, 0.5604314254978445, 0.8282008315103616]
    - primitive_poses:
        - position: [1.018299114950461, 0.9499350985255416, 0.82]
          orientation: [0, 0, 0.5604314254978443, 0.8282008315103616]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.0899995697467576, 1.32176833315445, 0.82]
          orientation: [0, 0, 0.5604314254978443, 0.8282008315103616]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7951991741731164, 0.3929553714033193, 0.82]
          orientation: [0, 0, 0.5604314254978443, 0.8282008315103616]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1331003710305875, 0.7647886060322278, 0.82]
          orientation: [0, 0, 0.5604314254978443, 0.8282008315103616]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.442599371959937, 0.8573618522788846, 0.35]
          orientation: [0, 0, 0.5604314254978443, 0.8282008315103616]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.442599371959937, 0.8573618522788846, 0.85]
          orientation: [0, 0, 0.5604314254978443, 0.8282008315103616]
    - primitive_poses:
        - position: [0.442599371959937, 0.8573618522788846, 0.6]
          orientation: [0, 0, 0.5604314254978443, 0.8282008315103616]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.5604314254978443, 0.8282008315103616]
          position: [0.442599371959937, 0.8573618522788846, 1.1]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.442599371959937, 0.8573618522788846, 1.35]
          orientation: [0, 0, 0.5604314254978443, 0.8282008315103616]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.442599371959937, 0.8573618522788846, 1.6]
          orientation: [0, 0, 0.5604314254978443, 0.8282008315103616]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.442599371959937, 0.8573618522788846, 0.9]
          orientation: [0, 0, 0.5604314254978443, 0.8282008315103616]
robot_model_name: ur5_robotiq85