robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9813194181408281, 0.1923855493007383]
          position: [-0.7975895283152233, 0.1705752548940187, 1.236985876425153]
      id: Can1
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [-0.8574664437640305, -0.1355508948906234, 1.286985876425153]
          orientation: [0, 0, 0.5657730205037318, 0.8245610282265856]
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.6908874628818016, 0.7229623182661372]
          position: [-1.191557893239936, 0.4586956691558894, 1.286985876425153]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [-0, -0, -0.883591802846579, 0.4682579694381425]
          position: [-0.9824066526685429, 0.4544399093654022, 1.336985876425153]
    - primitive_poses:
        - orientation: [0, 0, 0.8369100700874095, 0.547340419287931]
          position: [-0.6370081266351902, -0.04996864019902536, 1.336985876425153]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [-0.5535883332249719, 0.425311985783459, 1.336985876425153]
          orientation: [0, 0, 0.9999104623097408, 0.01338160541640895]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.7377531188036345, 0.6750706153399885]
          position: [-1.021290720532346, 0.1366182831007134, 1.336985876425153]
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.981319418140828, 0.1923855493007382]
          position: [-1.735448197764005, -0.3160991466242867, 0.7869858764251533]
    - primitive_poses:
        - position: [-0.9020701570075487, -0.655924162161594, 0.7869858764251533]
          orientation: [0, 0, 0.981319418140828, 0.1923855493007382]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitive_poses:
        - position: [-1.093556501749091, 1.258059374804575, 0.7869858764251533]
          orientation: [0, 0, 0.981319418140828, 0.1923855493007382]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-0.2601784609926351, 0.9182343592672672, 0.7869858764251533]
          orientation: [0, 0, 0.981319418140828, 0.1923855493007382]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.981319418140828, 0.1923855493007382]
          position: [-0.9978133293783198, 0.3010676063214902, 1.136985876425153]
      id: table_top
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