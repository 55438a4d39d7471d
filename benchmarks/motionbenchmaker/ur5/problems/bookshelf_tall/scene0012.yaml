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
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.875175273235792, 0.4719773872173478, 1.38]
          orientation: [0, 0, 0.2094544154753272, 0.9778184125070918]
    - primitive_poses:
        - orientation: [0, 0, 0.2094544154753272, 0.9778184125070918]
          position: [0.5980470465842608, 0.6009085286383266, 1.38]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.2094544154753272, 0.9778184125070918]
          position: [0.7057017801616858, -0.127110640572883, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2094544154753272, 0.9778184125070918]
          position: [0.9836346895822212, 0.2304273703617316, 0.7799999999999999]
    - id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.2094544154753272, 0.9778184125070918]
          position: [0.6428398764902996, 0.5011503962115825, 0.7799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.2094544154753272, 0.9778184125070918]
          position: [0.6136735051438794, 0.07784557374733446, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.110441531620805, -0.05198420683126992, 1.08]
          orientation: [0, 0, 0.2094544154753272, 0.9778184125070918]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6232313185338029, 0.5448206248045292, 1.08]
          orientation: [0, 0, 0.2094544154753272, 0.9778184125070918]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5268726714756172, 0.271159750993878, 1.08]
          orientation: [0, 0, 0.2094544154753272, 0.9778184125070918]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.027990957678835, 0.3757721358082096, 0.6999999999999998]
          orientation: [0, 0, 0.2094544154753271, 0.9778184125070918]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.027990957678835, 0.3757721358082096, 1]
          orientation: [0, 0, 0.2094544154753271, 0.9778184125070918]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.027990957678835, 0.3757721358082096, 1.3]
          orientation: [0, 0, 0.2094544154753271, 0.9778184125070918]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.027990957678835, 0.3757721358082096, 1.6]
          orientation: [0, 0, 0.2094544154753271, 0.9778184125070918]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.232799341711521, -0.08035671202967949, 0.82]
          orientation: [0, 0, 0.2094544154753271, 0.9778184125070918]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.8231825736461503, 0.8319009836460988, 0.82]
          orientation: [0, 0, 0.2094544154753271, 0.9778184125070918]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""