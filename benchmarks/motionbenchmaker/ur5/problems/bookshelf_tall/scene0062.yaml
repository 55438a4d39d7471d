fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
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
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.8275506139995575, 0.5613911125667701]
          position: [0.1299049198785391, 1.176089779927709, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - position: [-0.3142780849459293, 0.7841164546881273, 1.38]
          orientation: [0, 0, 0.8275506139995575, 0.5613911125667701]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.8275506139995575, 0.5613911125667701]
          position: [-0.2918803238185945, 0.5777793583366906, 1.38]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.1597438029835088, 1.187961631787142, 0.7799999999999999]
          orientation: [0, 0, 0.8275506139995575, 0.5613911125667701]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.2028752697401019, 0.8284397530567293, 0.7799999999999999]
          orientation: [0, 0, 0.8275506139995575, 0.5613911125667701]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.8275506139995575, 0.5613911125667701]
          position: [0.2897830488727815, 0.8092029464233464, 0.7799999999999999]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8275506139995575, 0.5613911125667701]
          position: [0.05651051630505197, 1.146888704154508, 1.08]
      id: Can7
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.8275506139995575, 0.5613911125667701]
          position: [-0.4504609877677558, 0.7299340229127549, 1.08]
    - id: Can9
      primitive_poses:
        - position: [-0.3744893295977908, 0.5449121134262284, 1.08]
          orientation: [0, 0, 0.8275506139995575, 0.5613911125667701]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_bottom
      primitive_poses:
        - position: [-0.2322382675834179, 1.139629816950672, 0.6999999999999998]
          orientation: [0, 0, 0.8275506139995573, 0.5613911125667701]
    - id: shelf_middle_bottom
      primitive_poses:
        - orientation: [0, 0, 0.8275506139995573, 0.5613911125667701]
          position: [-0.2322382675834179, 1.139629816950672, 1]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [-0.2322382675834179, 1.139629816950672, 1.3]
          orientation: [0, 0, 0.8275506139995573, 0.5613911125667701]
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.8275506139995573, 0.5613911125667701]
          position: [-0.2322382675834179, 1.139629816950672, 1.6]
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.8275506139995573, 0.5613911125667701]
          position: [0.2323412923151073, 1.324469835681716, 0.82]
      id: side_left
    - id: side_right
      primitive_poses:
        - position: [-0.6968178274819431, 0.9547897982196285, 0.82]
          orientation: [0, 0, 0.8275506139995573, 0.5613911125667701]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]