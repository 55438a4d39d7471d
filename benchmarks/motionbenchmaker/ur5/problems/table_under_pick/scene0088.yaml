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
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.9327372015239057, 0.04817673294120377, 1.251143105126828]
          orientation: [0, 0, 0.9999835776731407, 0.005731002008915125]
    - primitive_poses:
        - orientation: [0, 0, -0.7538688444868005, 0.657024935076392]
          position: [-0.8418340822457985, -0.3593696362727716, 1.301143105126828]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitive_poses:
        - orientation: [-0, -0, -0.9291111579682928, 0.3698005626534638]
          position: [-1.371554981431343, 0.09350907863883273, 1.301143105126828]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [-0, -0, -0.9973791504797969, 0.0723521263557545]
          position: [-1.121635608287238, 0.1830509108842205, 1.351143105126828]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - position: [-0.6088337297960318, -0.2346046263308031, 1.351143105126828]
          orientation: [0, 0, -0.8156085385530558, 0.5786041063104803]
    - primitive_poses:
        - orientation: [0, 0, 0.9004374087375248, 0.4349856008490996]
          position: [-0.6699883060810283, 0.3253983056148662, 1.351143105126828]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.9184067365441693, 0.3956375440605827]
          position: [-1.173215558474924, -0.1767065968595297, 1.351143105126828]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.9999835776731406, 0.005731002008915123]
          position: [-1.564591685580719, -0.8012480529504195, 0.8011431051268276]
    - primitive_poses:
        - position: [-0.6646508054719659, -0.8115636871569678, 0.8011431051268276]
          orientation: [0, 0, 0.9999835776731406, 0.005731002008915123]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.9999835776731406, 0.005731002008915123]
          position: [-1.545106598746128, 0.8986402761438917, 0.8011431051268276]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-0.6451657186373744, 0.8883246419373435, 0.8011431051268276]
          orientation: [0, 0, 0.9999835776731406, 0.005731002008915123]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-1.104878702109046, 0.04353829449346198, 1.151143105126827]
          orientation: [0, 0, 0.9999835776731406, 0.005731002008915123]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]