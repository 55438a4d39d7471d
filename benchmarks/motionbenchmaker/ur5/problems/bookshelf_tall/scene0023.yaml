world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.8677048008312548, 0.1742247431466679, 1.38]
          orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
      id: Can1
    - primitive_poses:
        - position: [-0.6896294147288685, 0.07606756555593577, 1.38]
          orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
          position: [-0.3763735275904888, 0.3826135623150779, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
          position: [-0.758256509539974, 0.5018908678709506, 0.7799999999999999]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
          position: [-0.7684420950405211, -0.1598817145303605, 0.7799999999999999]
    - primitive_poses:
        - position: [-0.3673367722278191, 0.4096677865047181, 0.7799999999999999]
          orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
          position: [-0.9072859761711931, 0.0557266818004773, 1.08]
    - primitive_poses:
        - position: [-0.6766581458189274, 0.114900930301353, 1.08]
          orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
      primitive_poses:
        - orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
          position: [-0.49532603986617, 0.02649371554781105, 1.08]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
          position: [-0.9145209003467993, 0.3497062731875138, 0.6999999999999998]
    - primitive_poses:
        - position: [-0.9145209003467993, 0.3497062731875138, 1]
          orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [-0.9145209003467993, 0.3497062731875138, 1.3]
          orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [-0.9145209003467993, 0.3497062731875138, 1.6]
          orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [-0.7561123342206808, 0.8239495927797534, 0.82]
          orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-1.072929466472917, -0.124537046404726, 0.82]
          orientation: [0, 0, 0.9870376485181503, 0.1604888793896956]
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
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85