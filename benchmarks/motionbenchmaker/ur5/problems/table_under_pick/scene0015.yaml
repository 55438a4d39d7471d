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
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1501639971126345, 0.9886611016780001]
          position: [0.8943893206166998, 0.2505664779247607, 1.175737603935386]
    - primitive_poses:
        - orientation: [0, 0, 0.3275561807125552, 0.9448317037848614]
          position: [0.6337980325709398, 0.558628609195831, 1.225737603935386]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, 0.1937946642014337, 0.9810421133300311]
          position: [1.397268786419662, 0.3956134331720559, 1.225737603935386]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4710414295887468, 0.8821110880217921]
          position: [1.016069445710927, 0.1205311410959725, 1.275737603935386]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.7462555328755407, 0.6656595824087886]
          position: [0.6682261792700526, 0.4136121600807851, 1.275737603935386]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - orientation: [0, 0, -0.4865927745958489, 0.873628909612722]
          position: [0.7602945500970786, -0.02533537670119446, 1.275737603935386]
    - primitive_poses:
        - orientation: [0, 0, 0.2825212459937398, 0.9592610414074705]
          position: [0.8733256219115941, 0.5661267234825933, 1.275737603935386]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [1.232281065396467, 1.25777038339657, 0.7257376039353858]
          orientation: [0, 0, 0.1501639971126345, 0.988661101678]
    - primitive_poses:
        - orientation: [0, 0, 0.1501639971126345, 0.988661101678]
          position: [0.3728696722483851, 0.9905400383246216, 0.7257376039353858]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [1.737049494976815, -0.3655622481053626, 0.7257376039353858]
          orientation: [0, 0, 0.1501639971126345, 0.988661101678]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1501639971126345, 0.988661101678]
          position: [0.8776381018287324, -0.6327925931773113, 0.7257376039353858]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.0549595836126, 0.3124888951096294, 1.075737603935386]
          orientation: [0, 0, 0.1501639971126345, 0.988661101678]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: ur5_robotiq85
name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]