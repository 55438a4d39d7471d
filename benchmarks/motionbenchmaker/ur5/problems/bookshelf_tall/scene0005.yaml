world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
          position: [1.030488257538313, -0.0799884451877844, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7860110923838337, 0.07516834578914879, 1.38]
          orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
    - primitive_poses:
        - position: [0.645577157181573, -0.1897068707484577, 1.38]
          orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
          position: [0.9670992609727267, 0.1759187146918453, 0.7799999999999999]
      id: Can4
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
          position: [0.7965124929636117, 0.03277323397587485, 0.7799999999999999]
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6416228330661149, -0.1737429036807125, 0.7799999999999999]
          orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
      id: Can6
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
          position: [0.9041382402606426, 0.4300980970217306, 1.08]
    - primitive_poses:
        - orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
          position: [0.7709609810343533, 0.1359270177983005, 1.08]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5407141965234303, 0.2336344643810424, 1.08]
          orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.085879588448224, 0.1123016104238621, 0.6999999999999998]
          orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
      id: shelf_bottom
    - primitive_poses:
        - position: [1.085879588448224, 0.1123016104238621, 1]
          orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_middle_top
      primitive_poses:
        - position: [1.085879588448224, 0.1123016104238621, 1.3]
          orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
    - id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
          position: [1.085879588448224, 0.1123016104238621, 1.6]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [1.206097930955932, -0.3730308015627054, 0.82]
          orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
      id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.1211098179894287, 0.9926391146769139]
          position: [0.9656612459405148, 0.5976340224104297, 0.82]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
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