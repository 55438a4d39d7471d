world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.6225483639704326, 0.78258132773389]
          position: [0.08532085073423283, 1.184106563160863, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.6225483639704326, 0.78258132773389]
          position: [-0.12743987275857, 0.9253218240911171, 1.44]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.6225483639704326, 0.78258132773389]
          position: [-0.02970884330426297, 0.9027677107068559, 0.4400000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6225483639704326, 0.78258132773389]
          position: [0.3421683290559315, 1.124831968583533, 0.6900000000000001]
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6225483639704326, 0.78258132773389]
          position: [0.622778450399748, 0.7521883861447383, 0.6900000000000001]
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.1397630355939151, 1.171542537005932, 0.9400000000000001]
          orientation: [0, 0, 0.6225483639704326, 0.78258132773389]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6225483639704326, 0.78258132773389]
          position: [-0.1707533655925065, 0.9353175995771588, 0.9400000000000001]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4085550259309825, 1.109511418939404, 1.19]
          orientation: [0, 0, 0.6225483639704326, 0.78258132773389]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2635700007199905, 0.8350855800850696, 1.19]
          orientation: [0, 0, 0.6225483639704326, 0.78258132773389]
    - primitive_poses:
        - position: [0.1830467500999862, 1.161553633685126, 1.44]
          orientation: [0, 0, 0.6225483639704326, 0.78258132773389]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.6225483639704325, 0.78258132773389]
          position: [0.7959658518771807, 1.225362491626909, 0.82]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1784235986319032, 1.450229560662385, 0.82]
          orientation: [0, 0, 0.6225483639704325, 0.78258132773389]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.6225483639704325, 0.78258132773389]
          position: [0.6610456104558949, 0.6407288213214585, 0.82]
    - primitive_poses:
        - position: [-0.313343840053189, 0.8655958903569345, 0.82]
          orientation: [0, 0, 0.6225483639704325, 0.78258132773389]
      id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [0.2413110059119959, 1.045479190991922, 0.35]
          orientation: [0, 0, 0.6225483639704325, 0.78258132773389]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6225483639704325, 0.78258132773389]
          position: [0.2413110059119959, 1.045479190991922, 0.85]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2413110059119959, 1.045479190991922, 0.6]
          orientation: [0, 0, 0.6225483639704325, 0.78258132773389]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2413110059119959, 1.045479190991922, 1.1]
          orientation: [0, 0, 0.6225483639704325, 0.78258132773389]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2413110059119959, 1.045479190991922, 1.35]
          orientation: [0, 0, 0.6225483639704325, 0.78258132773389]
    - primitive_poses:
        - position: [0.2413110059119959, 1.045479190991922, 1.6]
          orientation: [0, 0, 0.6225483639704325, 0.78258132773389]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.6225483639704325, 0.78258132773389]
          position: [0.2413110059119959, 1.045479190991922, 0.9]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85