robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
          position: [0.1421971245981599, 0.9975810793042734, 1.38]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
          position: [-0.3036563788351457, 0.8157685352472743, 1.38]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [0.1045168195327022, 0.598793580188591, 1.38]
          orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
          position: [-0.09282037561504958, 1.007257336402157, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
          position: [-0.04981338375100927, 0.8053171855362847, 0.7799999999999999]
    - primitive_poses:
        - orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
          position: [-0.04602371661485938, 0.6049917098176419, 0.7799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitive_poses:
        - orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
          position: [0.3104943356020765, 0.9906518630499381, 1.08]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
    - id: Can8
      primitive_poses:
        - position: [0.3502734195597472, 0.7888446132095726, 1.08]
          orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.465314949739399, 0.5839386205998438, 1.08]
          orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
    - primitive_poses:
        - position: [0.1192195957233693, 1.098611844352715, 0.6999999999999998]
          orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.1192195957233693, 1.098611844352715, 1]
          orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.1192195957233693, 1.098611844352715, 1.3]
          orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.1192195957233693, 1.098611844352715, 1.6]
          orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
    - primitive_poses:
        - position: [0.6187963401587939, 1.078043022818594, 0.82]
          orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-0.3803571487120552, 1.119180665886836, 0.82]
          orientation: [0, 0, 0.6924096897544684, 0.7215045540633274]
robot_model_name: ur5_robotiq85
name: ""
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