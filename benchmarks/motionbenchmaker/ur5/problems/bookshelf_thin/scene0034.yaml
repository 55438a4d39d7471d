world:
  collision_objects:
    - primitive_poses:
        - position: [0.3139310248128546, 1.185162577024524, 0.4400000000000001]
          orientation: [0, 0, 0.4990601677802907, 0.8665673366421726]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.4990601677802907, 0.8665673366421726]
          position: [0.3056010321633267, 0.8431505526385141, 1.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
    - primitive_poses:
        - position: [0.3382166326120232, 0.8242254506183544, 0.4400000000000001]
          orientation: [0, 0, 0.4990601677802907, 0.8665673366421726]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.4990601677802907, 0.8665673366421726]
          position: [0.6619992221310405, 0.9831970742099645, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.4990601677802907, 0.8665673366421726]
          position: [0.7324026622027229, 0.5955002172239822, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.2471800283670098, 1.22389463776558, 0.9400000000000001]
          orientation: [0, 0, 0.4990601677802907, 0.8665673366421726]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.2734365927800667, 0.8618138698356612, 0.9400000000000001]
          orientation: [0, 0, 0.4990601677802907, 0.8665673366421726]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7400088644081841, 0.9379322187928963, 1.19]
          orientation: [0, 0, 0.4990601677802907, 0.8665673366421726]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.629127214602653, 0.6554254786056747, 1.19]
          orientation: [0, 0, 0.4990601677802907, 0.8665673366421726]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4990601677802907, 0.8665673366421726]
          position: [0.301353153143938, 1.192460848442373, 1.44]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.102763583699442, 0.95867522472585, 0.82]
          orientation: [0, 0, 0.4990601677802906, 0.8665673366421726]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2378251028643181, 1.460553122596067, 0.82]
          orientation: [0, 0, 0.4990601677802906, 0.8665673366421726]
      id: leg_br
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8016368449773122, 0.4397121362247755, 0.82]
          orientation: [0, 0, 0.4990601677802906, 0.8665673366421726]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.06330163585781201, 0.9415900340949922, 0.82]
          orientation: [0, 0, 0.4990601677802906, 0.8665673366421726]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5197309739208151, 0.9501326294104211, 0.35]
          orientation: [0, 0, 0.4990601677802906, 0.8665673366421726]
    - primitive_poses:
        - position: [0.5197309739208151, 0.9501326294104211, 0.85]
          orientation: [0, 0, 0.4990601677802906, 0.8665673366421726]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5197309739208151, 0.9501326294104211, 0.6]
          orientation: [0, 0, 0.4990601677802906, 0.8665673366421726]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5197309739208151, 0.9501326294104211, 1.1]
          orientation: [0, 0, 0.4990601677802906, 0.8665673366421726]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4990601677802906, 0.8665673366421726]
          position: [0.5197309739208151, 0.9501326294104211, 1.35]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4990601677802906, 0.8665673366421726]
          position: [0.5197309739208151, 0.9501326294104211, 1.6]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.5197309739208151, 0.9501326294104211, 0.9]
          orientation: [0, 0, 0.4990601677802906, 0.8665673366421726]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]