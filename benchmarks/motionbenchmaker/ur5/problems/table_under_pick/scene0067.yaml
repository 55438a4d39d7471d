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
    - primitive_poses:
        - position: [0.2751516647197584, 0.6874587976260582, 1.316312187649768]
          orientation: [0, 0, 0.5781489536791796, 0.8159312393576251]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - id: Cube
      primitive_poses:
        - position: [-0.003634182697429655, 0.7866095434928096, 1.366312187649768]
          orientation: [0, 0, 0.9629241125184722, 0.2697724106177518]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.9322477199941838, 0.3618206580139479]
          position: [0.4013089344150437, 1.118127455642913, 1.366312187649768]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.4627968518668543, 0.7924771163356992, 1.416312187649768]
          orientation: [0, 0, 0.903991397527323, 0.4275506440137796]
      id: Object2
    - id: Object3
      primitive_poses:
        - position: [0.01396725964445666, 0.701044487981312, 1.416312187649768]
          orientation: [0, 0, 0.9712884275513537, 0.2379050031101047]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [0.4208256318498404, 0.401926475268063, 1.416312187649768]
          orientation: [0, 0, 0.6344004428318124, 0.773004578340129]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.1107717578805834, 0.9928486377453993, 1.416312187649768]
          orientation: [0, 0, 0.9052678857429869, 0.4248412115631235]
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [-0.2763646659832074, 1.617130988251751, 0.8663121876497681]
          orientation: [0, 0, 0.5781489536791795, 0.815931239357625]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5781489536791795, 0.815931239357625]
          position: [-0.5747034832306135, 0.7680173620959708, 0.8663121876497681]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.5781489536791795, 0.815931239357625]
          position: [1.3275166278666, 1.053602111228873, 0.8663121876497681]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.5781489536791795, 0.815931239357625]
          position: [1.029177810619194, 0.2044884850730927, 0.8663121876497681]
    - id: table_top
      primitive_poses:
        - position: [0.3764065723179935, 0.910809736662422, 1.216312187649768]
          orientation: [0, 0, 0.5781489536791795, 0.815931239357625]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_model_name: ur5_robotiq85
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]