fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.6909737260719608, 0.5468645375320467, 1.295599837483287]
          orientation: [0, 0, 0.3413217566672866, 0.9399465189177297]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.6927712494029189, 0.7211574002953305]
          position: [0.3978204511882278, 0.7588097359270588, 1.345599837483287]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - position: [1.077170904863371, 0.8736274061911437, 1.345599837483287]
          orientation: [0, 0, 0.8006393533361605, 0.5991465813049887]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.1527740483315993, 0.9882611447165037]
          position: [0.8643792802226843, 0.526770709094585, 1.395599837483287]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.2642930661590783, 0.964442416725972]
          position: [0.2315864683767339, 0.6004541111086654, 1.395599837483287]
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.2894035712430574, 0.9572071734748778]
          position: [0.6495187790474795, 0.2609668147597519, 1.395599837483287]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - position: [0.6666722380439201, 0.9261960038550823, 1.395599837483287]
          orientation: [0, 0, -0.3588280508307525, 0.9334036800532786]
    - primitive_poses:
        - position: [0.5966745626352734, 1.627908925164455, 0.845599837483287]
          orientation: [0, 0, 0.3413217566672865, 0.9399465189177296]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.3413217566672865, 0.9399465189177296]
          position: [-0.09362446253073073, 1.050425370545914, 0.845599837483287]
    - primitive_poses:
        - position: [1.687476832470294, 0.3240107665175582, 0.845599837483287]
          orientation: [0, 0, 0.3413217566672865, 0.9399465189177296]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [0.9971778073042901, -0.2534727881009823, 0.845599837483287]
          orientation: [0, 0, 0.3413217566672865, 0.9399465189177296]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.7969261849697816, 0.6872180685317361, 1.195599837483287]
          orientation: [0, 0, 0.3413217566672865, 0.9399465189177296]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]