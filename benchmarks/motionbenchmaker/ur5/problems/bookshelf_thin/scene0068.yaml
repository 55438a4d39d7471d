world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.7059600952253819, 0.7082516106225033]
          position: [-0.1306587094026185, 1.114268044925063, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.2485221283252478, 0.8146484301650442, 1.44]
          orientation: [0, 0, 0.7059600952253819, 0.7082516106225033]
      id: Can10
    - primitive_poses:
        - position: [-0.3798217707339604, 0.8150739335616435, 0.4400000000000001]
          orientation: [0, 0, 0.7059600952253819, 0.7082516106225033]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.1668940314879918, 1.113303764294943, 0.6900000000000001]
          orientation: [0, 0, 0.7059600952253819, 0.7082516106225033]
    - primitive_poses:
        - position: [0.1853950680400561, 0.813242232573724, 0.6900000000000001]
          orientation: [0, 0, 0.7059600952253819, 0.7082516106225033]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - primitive_poses:
        - position: [-0.1192347330216998, 1.114231023188647, 0.9400000000000001]
          orientation: [0, 0, 0.7059600952253819, 0.7082516106225033]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.08823135039027628, 0.8141289750530296, 0.9400000000000001]
          orientation: [0, 0, 0.7059600952253819, 0.7082516106225033]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.09259954871630863, 1.113544530790479, 1.19]
          orientation: [0, 0, 0.7059600952253819, 0.7082516106225033]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2886064313474637, 0.8129077550012852, 1.19]
          orientation: [0, 0, 0.7059600952253819, 0.7082516106225033]
    - primitive_poses:
        - position: [-0.1911323766080044, 1.114464022235653, 1.44]
          orientation: [0, 0, 0.7059600952253819, 0.7082516106225033]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5423983240441929, 1.312087915902222, 0.82]
          orientation: [0, 0, 0.7059600952253818, 0.7082516106225033]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.457596424912992, 1.315328603800962, 0.82]
          orientation: [0, 0, 0.7059600952253818, 0.7082516106225033]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5404539113049489, 0.7120910665279111, 0.82]
          orientation: [0, 0, 0.7059600952253818, 0.7082516106225033]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.459540837652236, 0.7153317544266511, 0.82]
          orientation: [0, 0, 0.7059600952253818, 0.7082516106225033]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.04142874319597842, 1.013709835164436, 0.35]
          orientation: [0, 0, 0.7059600952253818, 0.7082516106225033]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.04142874319597842, 1.013709835164436, 0.85]
          orientation: [0, 0, 0.7059600952253818, 0.7082516106225033]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.04142874319597842, 1.013709835164436, 0.6]
          orientation: [0, 0, 0.7059600952253818, 0.7082516106225033]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.04142874319597842, 1.013709835164436, 1.1]
          orientation: [0, 0, 0.7059600952253818, 0.7082516106225033]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.04142874319597842, 1.013709835164436, 1.35]
          orientation: [0, 0, 0.7059600952253818, 0.7082516106225033]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.04142874319597842, 1.013709835164436, 1.6]
          orientation: [0, 0, 0.7059600952253818, 0.7082516106225033]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.04142874319597842, 1.013709835164436, 0.9]
          orientation: [0, 0, 0.7059600952253818, 0.7082516106225033]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
robot_model_name: ur5_robotiq85