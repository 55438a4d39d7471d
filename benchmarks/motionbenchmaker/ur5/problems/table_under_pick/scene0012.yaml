fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: ur5_robotiq85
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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [-0.1561278019114366, 0.8646570210609953, 1.295124527600017]
          orientation: [0, 0, 0.7870328388237897, 0.6169111043035026]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - position: [-0.6297808553259003, 0.6949127125834398, 1.345124527600017]
          orientation: [0, 0, 0.5577163540929143, 0.830031606854406]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [-0.2960876161415014, 1.311390736097027, 1.345124527600017]
          orientation: [0, 0, 0.9176195824327801, 0.3974598117242679]
    - primitive_poses:
        - position: [-0.08203952453896951, 1.130825915416503, 1.395124527600017]
          orientation: [0, 0, 0.8958104248721486, 0.4444363651754668]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - orientation: [0, 0, 0.5373234331726489, 0.8433762672517874]
          position: [-0.2941817749923621, 0.6969677073172348, 1.395124527600017]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - id: Object4
      primitive_poses:
        - position: [0.03252740185737402, 0.7123065850991764, 1.395124527600017]
          orientation: [0, 0, 0.9788471623982273, 0.2045928460746814]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitive_poses:
        - position: [-0.5119380703036495, 1.048120952617329, 1.395124527600017]
          orientation: [0, 0, 0.6149955551351511, 0.7885305746538985]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-1.157474747686712, 1.325562867883806, 0.8451245276000174]
          orientation: [0, 0, 0.7870328388237896, 0.6169111043035026]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.942517506790052, 0.4516101319843777, 0.8451245276000174]
          orientation: [0, 0, 0.7870328388237896, 0.6169111043035026]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.4933248645677639, 1.731593211799718, 0.8451245276000174]
          orientation: [0, 0, 0.7870328388237896, 0.6169111043035026]
    - id: table_leg_right_front
      primitive_poses:
        - position: [0.7082821054644233, 0.8576404759002896, 0.8451245276000174]
          orientation: [0, 0, 0.7870328388237896, 0.6169111043035026]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-0.224596321111144, 1.091601671892048, 1.195124527600017]
          orientation: [0, 0, 0.7870328388237896, 0.6169111043035026]