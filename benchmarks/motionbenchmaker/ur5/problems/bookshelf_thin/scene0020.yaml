name: ""
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [-0.8332414542236997, 0.9088467541039783, 0.4400000000000001]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.5170675804441771, 0.6945792447993706, 1.44]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.4592994220899953, 0.7129476127435564, 0.4400000000000001]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
      id: Can2
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
          position: [-0.06789960715301271, 1.152200204353956, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.06584764660543009, 0.8380522930084854, 0.6900000000000001]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.5177369164082818, 1.009166785134263, 0.9400000000000001]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.4845037799167173, 0.7049334587260494, 0.9400000000000001]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
      id: Can6
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.001974816830449866, 1.174417965248239, 1.19]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
      id: Can7
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.04341681371110301, 0.8727947855423794, 1.19]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
      id: Can8
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
          position: [-0.5955283328742401, 0.9844316818999619, 1.44]
      id: Can9
    - id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
          position: [0.008622667680653409, 1.386398673820689, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-0.944362243932325, 1.083380921472739, 0.82]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
      id: leg_br
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
      primitive_poses:
        - position: [0.1904333190894237, 0.8146077268529022, 0.82]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
    - primitive_poses:
        - position: [-0.7625515925235548, 0.5115899745049517, 0.82]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
    - primitive_poses:
        - orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
          position: [-0.3769644624214507, 0.9489943241628204, 0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.3769644624214507, 0.9489943241628204, 0.85]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.3769644624214507, 0.9489943241628204, 0.6]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.3769644624214507, 0.9489943241628204, 1.1]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.3769644624214507, 0.9489943241628204, 1.35]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.3769644624214507, 0.9489943241628204, 1.6]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
    - primitive_poses:
        - position: [-0.3769644624214507, 0.9489943241628204, 0.9]
          orientation: [0, 0, 0.8071609976788864, 0.5903313678147425]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]