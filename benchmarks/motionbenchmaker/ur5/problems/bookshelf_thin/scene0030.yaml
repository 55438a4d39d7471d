world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.6565476987811014, 0.9102762977648181, 0.4400000000000001]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
          position: [-0.766773683293026, 0.5316412058352386, 1.44]
      id: Can10
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
          position: [-0.428041820889273, 0.6841543197224662, 0.4400000000000001]
      id: Can2
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [-0.2761263413158629, 1.081559995154564, 0.6900000000000001]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
    - primitive_poses:
        - orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
          position: [-0.1653816188071367, 0.8024163722779074, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - primitive_poses:
        - position: [-0.7967279705070768, 0.8471605058379192, 0.9400000000000001]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.6845104312985433, 0.5686800147359901, 0.9400000000000001]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
    - primitive_poses:
        - position: [-0.3904256943935915, 1.030097017537177, 1.19]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.2937485103852974, 0.74461952312507, 1.19]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.6366602457489349, 0.9192305702318304, 1.44]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1298311340244222, 1.366766445510051, 0.82]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
    - primitive_poses:
        - position: [-1.041668226755827, 0.9562142365047416, 0.82]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
          position: [0.1165001913787635, 0.8196641898712079, 0.82]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.7953369013526413, 0.4091119808658984, 0.82]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4625840176885318, 0.8879392131879746, 0.35]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4625840176885318, 0.8879392131879746, 0.85]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
    - primitive_poses:
        - position: [-0.4625840176885318, 0.8879392131879746, 0.6]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.4625840176885318, 0.8879392131879746, 1.1]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4625840176885318, 0.8879392131879746, 1.35]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4625840176885318, 0.8879392131879746, 1.6]
          orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.8398071829310909, 0.5428847902615667]
          position: [-0.4625840176885318, 0.8879392131879746, 0.9]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world