robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
          position: [-0.6781921147314406, 0.6572838753534079, 1.38]
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
          position: [-0.1669147308110162, 0.808865123785951, 1.38]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
          position: [-0.5849745918093211, 0.2201401382065259, 1.38]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.6821718686564417, 0.6541136197151874, 0.7799999999999999]
          orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.608175026401272, 0.4573589838636272, 0.7799999999999999]
          orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.05896621829903645, 0.7331007439117478, 0.7799999999999999]
          orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.2357597720862113, 1.009723663148015, 1.08]
          orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
      id: Can7
    - primitive_poses:
        - position: [-0.564674323600199, 0.4920114651276836, 1.08]
          orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
          position: [-0.5063322622227688, 0.2827862950978703, 1.08]
      id: Can9
    - id: shelf_bottom
      primitive_poses:
        - position: [-0.5504165970719982, 0.886919436455927, 0.6999999999999998]
          orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
          position: [-0.5504165970719982, 0.886919436455927, 1]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
          position: [-0.5504165970719982, 0.886919436455927, 1.3]
    - primitive_poses:
        - orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
          position: [-0.5504165970719982, 0.886919436455927, 1.6]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-0.1593336276195832, 1.198454524374257, 0.82]
          orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.9008524229408109, 0.4341254566155621]
          position: [-0.9414995665244132, 0.5753843485375973, 0.82]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_right