world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.8708588980120922, 0.4915330912086842]
          position: [-0.6897887094334677, 0.7763663412316069, 0.4400000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.8708588980120922, 0.4915330912086842]
          position: [-0.6611048835823666, 0.443259813631213, 1.44]
      id: Can10
    - primitive_poses:
        - position: [-0.4465736107985542, 0.5727612336904742, 0.4400000000000001]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086842]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.8708588980120922, 0.4915330912086842]
          position: [-0.3076586801740593, 1.00703845161548, 0.6900000000000001]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8708588980120922, 0.4915330912086842]
          position: [-0.109985076010212, 0.7759423021898982, 0.6900000000000001]
    - primitive_poses:
        - position: [-0.6249898705820743, 0.8154820446931856, 0.9400000000000001]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086842]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      primitive_poses:
        - position: [-0.4612470009630529, 0.5639036678972527, 0.9400000000000001]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086842]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8708588980120922, 0.4915330912086842]
          position: [-0.4212946270366957, 0.9384423150358041, 1.19]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.09343190544599529, 0.7859345940675931, 1.19]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086842]
    - primitive_poses:
        - position: [-0.6349430756631576, 0.8094738102040338, 1.44]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086842]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1770453191861186, 1.319497285874298, 0.82]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086841]
    - primitive_poses:
        - orientation: [0, 0, 0.8708588980120922, 0.4915330912086841]
          position: [-1.033157251479062, 0.8027068453806266, 0.82]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.133028945110084, 0.8058301264985314, 0.82]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086841]
    - primitive_poses:
        - position: [-0.7230829871828597, 0.2890396860048604, 0.82]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086841]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [-0.4500641531844891, 0.804268485939579, 0.35]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086841]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.4500641531844891, 0.804268485939579, 0.85]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086841]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.4500641531844891, 0.804268485939579, 0.6]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086841]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4500641531844891, 0.804268485939579, 1.1]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086841]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.8708588980120922, 0.4915330912086841]
          position: [-0.4500641531844891, 0.804268485939579, 1.35]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4500641531844891, 0.804268485939579, 1.6]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086841]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.4500641531844891, 0.804268485939579, 0.9]
          orientation: [0, 0, 0.8708588980120922, 0.4915330912086841]
name: ""
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]