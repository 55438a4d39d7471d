world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [-0.8657169949703363, 0.06331783158439637, 1.347856163404384]
          orientation: [0, 0, 0.9995006525935727, 0.03159818768572904]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9999378684404205, 0.01114716371228861]
          position: [-0.7944083550772595, -0.4553628151672318, 1.397856163404384]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - position: [-1.429634814271094, -0.04253754920424391, 1.397856163404384]
          orientation: [0, 0, 0.7098457082364448, 0.7043572037668817]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.8628087431972504, 0.5055304863827523]
          position: [-1.081286100431756, 0.2226978268850276, 1.447856163404384]
      id: Object2
    - primitive_poses:
        - position: [-0.7539936459244484, -0.272868517215857, 1.447856163404384]
          orientation: [0, 0, 0.9857014941610085, 0.1685009329610834]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [-0.6239127749884708, 0.1663946217521954, 1.447856163404384]
          orientation: [-0, -0, -0.9974528365239997, 0.0713290888083354]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.8124272063063924, 0.5830626333878642]
          position: [-1.135502792041856, -0.2426918823883939, 1.447856163404384]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-1.561080653814264, -0.7926089863120201, 0.897856163404384]
          orientation: [0, 0, 0.9995006525935726, 0.03159818768572903]
    - primitive_poses:
        - orientation: [0, 0, 0.9995006525935726, 0.03159818768572903]
          position: [-0.662877855651304, -0.8494573228948088, 0.897856163404384]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-1.453700462491218, 0.9039962991069033, 0.897856163404384]
          orientation: [0, 0, 0.9995006525935726, 0.03159818768572903]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.9995006525935726, 0.03159818768572903]
          position: [-0.5554976643282589, 0.8471479625241146, 0.897856163404384]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9995006525935726, 0.03159818768572903]
          position: [-1.058289159071261, 0.02726948810604727, 1.247856163404384]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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