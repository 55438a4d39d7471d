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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7195677963411767, 0.5505690412521063, 1.247243933987417]
          orientation: [0, 0, 0.365601868903021, 0.9307713325272853]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.1622834224589851, 0.9867441871098095]
          position: [0.3802141295466621, 0.7228836764501383, 1.297243933987417]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - position: [1.056846331760369, 0.9335312704816507, 1.297243933987417]
          orientation: [0, 0, 0.6498639999939765, 0.7600505124738943]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitive_poses:
        - position: [0.9563308392214791, 0.4673692923811643, 1.347243933987417]
          orientation: [0, 0, 0.6753971081811723, 0.7374542333328288]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.5016428901558533, 0.5783008526904699, 1.347243933987417]
          orientation: [0, 0, -0.2661604223768322, 0.9639287471385977]
      id: Object3
    - primitive_poses:
        - orientation: [0, 0, 0.2921278748456491, 0.9563792682498743]
          position: [0.7055009791846854, 0.3127848278470554, 1.347243933987417]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.3618510805718121, 0.9322359119284196]
          position: [0.6097733228151215, 0.8721113734516202, 1.347243933987417]
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.365601868903021, 0.9307713325272853]
          position: [0.5992620432439094, 1.629540065140146, 0.7972439339874172]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.365601868903021, 0.9307713325272853]
          position: [-0.06014144897440346, 1.01701493549215, 0.7972439339874172]
    - id: table_leg_right_back
      primitive_poses:
        - position: [1.756253954801234, 0.3840001353944436, 0.7972439339874172]
          orientation: [0, 0, 0.365601868903021, 0.9307713325272853]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [1.096850462582921, -0.228524994253552, 0.7972439339874172]
          orientation: [0, 0, 0.365601868903021, 0.9307713325272853]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.365601868903021, 0.9307713325272853]
          position: [0.8480562529134151, 0.7005075354432967, 1.147243933987417]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
name: ""
robot_model_name: ur5_robotiq85