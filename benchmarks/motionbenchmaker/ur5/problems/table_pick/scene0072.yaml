name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
world:
  collision_objects:
    - id: Can1
      pose:
        position: [0.04263570256222464, -0.08463370504328918, 0.237692818110051]
        orientation: [0, 0, 0.2149613253065873, 0.9766225620076754]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.85, 0, 0.8]
          orientation: [0, 0, 0, 1]
    - id: Cube
      pose:
        position: [-0.1568341342633061, 0.1412662645605519, 0.237692818110051]
        orientation: [0, 0, 0.03540240770916223, 0.9993731382863932]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.75, 0.4, 0.85]
          orientation: [0, 0, 0, 1]
    - id: Object1
      pose:
        position: [0.1730272934189392, 1.226755374781147, 0.237692818110051]
        orientation: [0, 0, -0.2735162755578163, 0.961867374956122]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.35, 0, 0.85]
          orientation: [0, 0, 0, 1]
    - id: Object2
      pose:
        position: [0.1680698290398895, -0.2036065541048654, 0.237692818110051]
        orientation: [0, 0, 0.3046136908949741, 0.9524759835918917]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.05, -0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object3
      pose:
        position: [0.4080898234946154, -0.2700598367977917, 0.237692818110051]
        orientation: [0, 0, 0.4873813791722509, 0.8731892070085125]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.65, 0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object4
      pose:
        position: [0.2113384572528886, -0.4663116678165373, 0.237692818110051]
        orientation: [0, 0, 0.535286896424267, 0.8446703135049061]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.65, -0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object5
      pose:
        position: [0.9974271391269457, -0.4464601402951601, 0.237692818110051]
        orientation: [0, 0, 0.6495799759968839, 0.7602932689323825]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.05, 0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: table_leg_left_back
      pose:
        position: [0.04720619296693176, -0.03981533033468462, 0.237692818110051]
        orientation: [0, 0, 0.2149613253065873, 0.9766225620076753]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.5, 0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_left_front
      pose:
        position: [0.04720619296693176, -0.03981533033468462, 0.237692818110051]
        orientation: [0, 0, 0.2149613253065873, 0.9766225620076753]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6, 0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_right_back
      pose:
        position: [0.04720619296693176, -0.03981533033468462, 0.237692818110051]
        orientation: [0, 0, 0.2149613253065873, 0.9766225620076753]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.5, -0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_right_front
      pose:
        position: [0.04720619296693176, -0.03981533033468462, 0.237692818110051]
        orientation: [0, 0, 0.2149613253065873, 0.9766225620076753]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6, -0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_top
      pose:
        position: [0.04720619296693176, -0.03981533033468462, 0.237692818110051]
        orientation: [0, 0, 0.2149613253065873, 0.9766225620076753]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.05, 0, 0.7]
          orientation: [0, 0, 0, 1]