world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.3562226873737058, 0.9344010900037815]
          position: [0.8674146047943029, 0.5782187336166305, 1.38]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitive_poses:
        - position: [0.4356035416803861, 0.7618153822575275, 1.38]
          orientation: [0, 0, 0.3562226873737058, 0.9344010900037815]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2916698660853612, 0.6227230229005133, 1.38]
          orientation: [0, 0, 0.3562226873737058, 0.9344010900037815]
      id: Can3
    - primitive_poses:
        - position: [0.9058517279489688, 0.5351335950165773, 0.7799999999999999]
          orientation: [0, 0, 0.3562226873737058, 0.9344010900037815]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - primitive_poses:
        - position: [0.5112611886738404, 0.6770088218458601, 0.7799999999999999]
          orientation: [0, 0, 0.3562226873737058, 0.9344010900037815]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      primitive_poses:
        - position: [0.4238582951209049, 0.4745496863216457, 0.7799999999999999]
          orientation: [0, 0, 0.3562226873737058, 0.9344010900037815]
    - primitive_poses:
        - orientation: [0, 0, 0.3562226873737058, 0.9344010900037815]
          position: [0.8011543241352096, 0.6524915496228645, 1.08]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3562226873737058, 0.9344010900037815]
          position: [0.7476095824174248, 0.4120799596787615, 1.08]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3562226873737058, 0.9344010900037815]
          position: [0.6589927826630959, 0.2109815221631896, 1.08]
    - primitive_poses:
        - position: [0.886229328098343, 0.7073444559841742, 0.6999999999999998]
          orientation: [0, 0, 0.3562226873737058, 0.9344010900037816]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_bottom
    - primitive_poses:
        - position: [0.886229328098343, 0.7073444559841742, 1]
          orientation: [0, 0, 0.3562226873737058, 0.9344010900037816]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.3562226873737058, 0.9344010900037816]
          position: [0.886229328098343, 0.7073444559841742, 1.3]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.886229328098343, 0.7073444559841742, 1.6]
          orientation: [0, 0, 0.3562226873737058, 0.9344010900037816]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.21908419546441, 0.3342390589839191, 0.82]
          orientation: [0, 0, 0.3562226873737058, 0.9344010900037816]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitive_poses:
        - position: [0.5533744607322758, 1.080449852984429, 0.82]
          orientation: [0, 0, 0.3562226873737058, 0.9344010900037816]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
robot_model_name: ur5_robotiq85