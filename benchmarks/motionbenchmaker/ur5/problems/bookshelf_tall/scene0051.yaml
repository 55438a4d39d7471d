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
    - id: Can1
      primitive_poses:
        - position: [-0.2874262856312307, 1.062523182876771, 1.38]
          orientation: [0, 0, 0.7809381974737022, 0.6246083026397626]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1255104651101789, 0.8939817846275171, 1.38]
          orientation: [0, 0, 0.7809381974737022, 0.6246083026397626]
    - primitive_poses:
        - orientation: [0, 0, 0.7809381974737022, 0.6246083026397626]
          position: [0.09095401097854143, 0.7377265668636286, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitive_poses:
        - position: [-0.2666362157707802, 1.067205801503218, 0.7799999999999999]
          orientation: [0, 0, 0.7809381974737022, 0.6246083026397626]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitive_poses:
        - position: [0.1195171236179011, 0.9491701874887465, 0.7799999999999999]
          orientation: [0, 0, 0.7809381974737022, 0.6246083026397626]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.7809381974737022, 0.6246083026397626]
          position: [-0.06225345985728041, 0.7032191235764131, 0.7799999999999999]
      id: Can6
    - primitive_poses:
        - position: [0.1083115817815729, 1.151656577885847, 1.08]
          orientation: [0, 0, 0.7809381974737022, 0.6246083026397626]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.08942786929255944, 0.942393081701921, 1.08]
          orientation: [0, 0, 0.7809381974737022, 0.6246083026397626]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.7809381974737022, 0.6246083026397626]
          position: [-0.3566941076869651, 0.6369012482077779, 1.08]
    - primitive_poses:
        - orientation: [0, 0, 0.780938197473702, 0.6246083026397626]
          position: [-0.2144241343491726, 1.181470833870606, 0.6999999999999998]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [-0.2144241343491726, 1.181470833870606, 1]
          orientation: [0, 0, 0.780938197473702, 0.6246083026397626]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.780938197473702, 0.6246083026397626]
          position: [-0.2144241343491726, 1.181470833870606, 1.3]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
      primitive_poses:
        - position: [-0.2144241343491726, 1.181470833870606, 1.6]
          orientation: [0, 0, 0.780938197473702, 0.6246083026397626]
    - primitive_poses:
        - orientation: [0, 0, 0.780938197473702, 0.6246083026397626]
          position: [0.2733563476414322, 1.29133530214408, 0.82]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_left
    - primitive_poses:
        - position: [-0.7022046163397775, 1.071606365597131, 0.82]
          orientation: [0, 0, 0.780938197473702, 0.6246083026397626]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_right
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]