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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [-1.075783474403198, 0.369645358582922, 1.38]
          orientation: [0, 0, 0.9998927132961033, 0.01464793150437797]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.8799329970910935, 0.2251191146961045, 1.38]
          orientation: [0, 0, 0.9998927132961033, 0.01464793150437797]
      id: Can2
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.6781581170292899, 0.2827543791013918, 1.38]
          orientation: [0, 0, 0.9998927132961033, 0.01464793150437797]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-1.0903961551987, -0.1289908271422138, 0.7799999999999999]
          orientation: [0, 0, 0.9998927132961033, 0.01464793150437797]
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9998927132961033, 0.01464793150437797]
          position: [-0.8851739680630354, 0.04627870809872089, 0.7799999999999999]
    - primitive_poses:
        - orientation: [0, 0, 0.9998927132961033, 0.01464793150437797]
          position: [-0.6811389102760977, 0.1810392047385135, 0.7799999999999999]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.08411405895289, 0.08537644428503012, 1.08]
          orientation: [0, 0, 0.9998927132961033, 0.01464793150437797]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.8927102887317812, -0.2108871224052732, 1.08]
          orientation: [0, 0, 0.9998927132961033, 0.01464793150437797]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9998927132961033, 0.01464793150437797]
          position: [-0.6911450296738281, -0.1604048656698767, 1.08]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9998927132961032, 0.01464793150437797]
          position: [-1.182326524477468, 0.1478383728564538, 0.6999999999999998]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-1.182326524477468, 0.1478383728564538, 1]
          orientation: [0, 0, 0.9998927132961032, 0.01464793150437797]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-1.182326524477468, 0.1478383728564538, 1.3]
          orientation: [0, 0, 0.9998927132961032, 0.01464793150437797]
    - primitive_poses:
        - position: [-1.182326524477468, 0.1478383728564538, 1.6]
          orientation: [0, 0, 0.9998927132961032, 0.01464793150437797]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.9998927132961032, 0.01464793150437797]
          position: [-1.16768016450138, 0.6476238109590968, 0.82]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-1.196972884453556, -0.3519470652461895, 0.82]
          orientation: [0, 0, 0.9998927132961032, 0.01464793150437797]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]