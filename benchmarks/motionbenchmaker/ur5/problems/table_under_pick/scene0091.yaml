name: ""
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.8009475326113243, 0.5987345405134332]
          position: [-0.2684242833339101, 0.9064844693356633, 1.265145562550414]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.9984508371823291, 0.05564104357312424]
          position: [-0.583646044210531, 0.5996678014410748, 1.315145562550414]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - position: [-0.3798792955835266, 1.360320194862657, 1.315145562550414]
          orientation: [0, 0, 0.2662395098908363, 0.9639069059681477]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.5657206225278749, 0.8245969786790841]
          position: [-0.2254033057657161, 1.167433755350336, 1.365145562550414]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.3638133789893285, 0.9314718596223761]
          position: [-0.3398019318304213, 0.64390458928098, 1.365145562550414]
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.960469774030135, 0.2783842904592527]
          position: [-0.05927443691218803, 0.770480398677719, 1.365145562550414]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.9087530272632757, 0.4173343209464475]
          position: [-0.5758701808128638, 0.9433369913500885, 1.365145562550414]
    - id: table_leg_left_back
      primitive_poses:
        - position: [-1.249715658750404, 1.263274768402083, 0.8151455625504136]
          orientation: [0, 0, 0.8009475326113241, 0.5987345405134333]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.8009475326113241, 0.5987345405134333]
          position: [-0.994985148757302, 0.4000758531579464, 0.8151455625504136]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.3807711811551872, 1.744432398389054, 0.8151455625504136]
          orientation: [0, 0, 0.8009475326113241, 0.5987345405134333]
    - primitive_poses:
        - position: [0.6355016911482894, 0.8812334831449171, 0.8151455625504136]
          orientation: [0, 0, 0.8009475326113241, 0.5987345405134333]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.8009475326113241, 0.5987345405134333]
          position: [-0.3071069838010573, 1.0722541257735, 1.165145562550413]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]