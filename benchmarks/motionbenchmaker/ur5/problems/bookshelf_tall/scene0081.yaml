robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [1.008604673912244, -0.2396578656576746, 1.38]
          orientation: [0, 0, 0.004248595319669085, 0.9999909746781765]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.004248595319669085, 0.9999909746781765]
          position: [0.806913289953711, -0.04146084455006685, 1.38]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.608201960206865, -0.1939648551226991, 1.38]
          orientation: [0, 0, 0.004248595319669085, 0.9999909746781765]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.007955229055418, -0.1632293965328291, 0.7799999999999999]
          orientation: [0, 0, 0.004248595319669085, 0.9999909746781765]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.004248595319669085, 0.9999909746781765]
          position: [0.8056274652527133, 0.1098585668322151, 0.7799999999999999]
    - primitive_poses:
        - orientation: [0, 0, 0.004248595319669085, 0.9999909746781765]
          position: [0.6069695672588075, -0.04893344038392362, 0.7799999999999999]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.004248595319669085, 0.9999909746781765]
          position: [1.009090055894694, -0.2967789614205142, 1.08]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.004248595319669085, 0.9999909746781765]
          position: [0.8081494223723863, -0.1869323305460814, 1.08]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6087835041908489, -0.2624025615076166, 1.08]
          orientation: [0, 0, 0.004248595319669085, 0.9999909746781765]
    - primitive_poses:
        - position: [1.107389631784357, -0.09624348011604639, 0.6999999999999998]
          orientation: [0, 0, 0.004248595319669086, 0.9999909746781767]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.107389631784357, -0.09624348011604639, 1]
          orientation: [0, 0, 0.004248595319669086, 0.9999909746781767]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.107389631784357, -0.09624348011604639, 1.3]
          orientation: [0, 0, 0.004248595319669086, 0.9999909746781767]
    - primitive_poses:
        - position: [1.107389631784357, -0.09624348011604639, 1.6]
          orientation: [0, 0, 0.004248595319669086, 0.9999909746781767]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.004248595319669086, 0.9999909746781767]
          position: [1.111638188759086, -0.596225429553856, 0.82]
    - primitive_poses:
        - position: [1.103141074809628, 0.4037384693217633, 0.82]
          orientation: [0, 0, 0.004248595319669086, 0.9999909746781767]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box