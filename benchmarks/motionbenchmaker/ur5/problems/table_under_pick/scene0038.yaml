world:
  collision_objects:
    - primitive_poses:
        - position: [-0.8449572201297404, 0.2530777757689088, 1.27782654809827]
          orientation: [0, 0, 0.9847728483536244, 0.1738460156158018]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9755480614323709, 0.2197862139342301]
          position: [-0.9252136201421293, -0.1857663360313346, 1.32782654809827]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [-1.241742513872307, 0.4637089512801585, 1.32782654809827]
          orientation: [0, 0, 0.773615078236515, 0.6336558298675324]
    - primitive_poses:
        - position: [-0.9159661331688884, 0.546750263606459, 1.37782654809827]
          orientation: [0, 0, 0.823897363989049, 0.566739034840461]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [-0, -0, -0.9612888509403729, 0.2755426374587746]
          position: [-0.7028548091071516, -0.09738457350160612, 1.37782654809827]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-0.65747149814452, 0.3608495883666675, 1.37782654809827]
          orientation: [0, 0, 0.9662757749192687, 0.2575094693485402]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-1.054845737979948, 0.09816423503067395, 1.37782654809827]
          orientation: [0, 0, -0.840581711802999, 0.5416847660607972]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-1.789078401359659, -0.3217714164529939, 0.8278265480982702]
          orientation: [0, 0, 0.9847728483536243, 0.1738460156158018]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.9434787882215396, -0.6299293212042171, 0.8278265480982702]
          orientation: [0, 0, 0.9847728483536243, 0.1738460156158018]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-1.207002359051793, 1.275472297252342, 0.8278265480982702]
          orientation: [0, 0, 0.9847728483536243, 0.1738460156158018]
    - primitive_poses:
        - position: [-0.3614027459136736, 0.9673143925011185, 0.8278265480982702]
          orientation: [0, 0, 0.9847728483536243, 0.1738460156158018]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-1.075240573636666, 0.3227714880240624, 1.17782654809827]
          orientation: [0, 0, 0.9847728483536243, 0.1738460156158018]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
robot_model_name: ur5_robotiq85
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