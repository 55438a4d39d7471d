robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.08789952992498372, 0.9961293453357185]
          position: [1.025578995093498, 0.2972936478003091, 1.38]
    - primitive_poses:
        - orientation: [0, 0, 0.08789952992498372, 0.9961293453357185]
          position: [0.811960508921201, 0.356210937693471, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6036050182437703, 0.3855387483896999, 1.38]
          orientation: [0, 0, 0.08789952992498372, 0.9961293453357185]
    - primitive_poses:
        - orientation: [0, 0, 0.08789952992498372, 0.9961293453357185]
          position: [1.099477202666152, -0.1181749722649036, 0.7799999999999999]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - position: [0.793122487949603, 0.4621215793032084, 0.7799999999999999]
          orientation: [0, 0, 0.08789952992498372, 0.9961293453357185]
    - primitive_poses:
        - orientation: [0, 0, 0.08789952992498372, 0.9961293453357185]
          position: [0.6889598413123142, -0.09434096346032322, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.08789952992498372, 0.9961293453357185]
          position: [1.073487297057891, 0.0279448129555048, 1.08]
    - primitive_poses:
        - orientation: [0, 0, 0.08789952992498372, 0.9961293453357185]
          position: [0.8740444380893537, 0.007164252706433449, 1.08]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6589924902533555, 0.07414071424795615, 1.08]
          orientation: [0, 0, 0.08789952992498372, 0.9961293453357185]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.156907858075567, 0.1299814205098567, 0.6999999999999998]
          orientation: [0, 0, 0.0878995299249837, 0.9961293453357184]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.156907858075567, 0.1299814205098567, 1]
          orientation: [0, 0, 0.0878995299249837, 0.9961293453357184]
      id: shelf_middle_bottom
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.156907858075567, 0.1299814205098567, 1.3]
          orientation: [0, 0, 0.0878995299249837, 0.9961293453357184]
      id: shelf_middle_top
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.0878995299249837, 0.9961293453357184]
          position: [1.156907858075567, 0.1299814205098567, 1.6]
    - primitive_poses:
        - position: [1.244467159275058, -0.3622922521291103, 0.82]
          orientation: [0, 0, 0.0878995299249837, 0.9961293453357184]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_left
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_right
      primitive_poses:
        - position: [1.069348556876075, 0.6222550931488238, 0.82]
          orientation: [0, 0, 0.0878995299249837, 0.9961293453357184]
name: ""
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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