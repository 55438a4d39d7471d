world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
          position: [0.9699409179875628, -0.1140389094512707, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.7818263368309603, -0.2355952421321415, 1.38]
          orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitive_poses:
        - position: [0.6102508554705616, -0.5114273126706048, 1.38]
          orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.9787557996528606, -0.1962636006254123, 0.7799999999999999]
          orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.7947987068636004, -0.3566007371837296, 0.7799999999999999]
          orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
          position: [0.5649979008875913, -0.08931044751170199, 0.7799999999999999]
    - primitive_poses:
        - orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
          position: [0.9399029077943476, 0.1661538606168914, 1.08]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7199238890816033, 0.3418271036665714, 1.08]
          orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
    - primitive_poses:
        - orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
          position: [0.5687203033544845, -0.124032796022755, 1.08]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
          position: [1.060807533047223, -0.02349831190429456, 0.6999999999999998]
    - primitive_poses:
        - position: [1.060807533047223, -0.02349831190429456, 1]
          orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
          position: [1.060807533047223, -0.02349831190429456, 1.3]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.060807533047223, -0.02349831190429456, 1.6]
          orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
    - primitive_poses:
        - position: [1.1141045407911, -0.5206496258576513, 0.82]
          orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.05337308354070672, 0.9985746411527566]
          position: [1.007510525303345, 0.4736530020490622, 0.82]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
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
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]