robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.1136228043923237, 0.9935239596114549]
          position: [0.7895984904591508, 0.2133915973639373, 1.362326455147695]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.4040618384694828, 0.91473167141663]
          position: [0.5453538798648565, 0.6907945223760406, 1.412326455147695]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, 0.124258207265238, 0.9922499170709107]
          position: [1.226400101533737, 0.3442682651302801, 1.412326455147695]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [0, 0, -0.519278176950535, 0.8546052743477125]
          position: [1.082241212014975, 0.05693980747300054, 1.462326455147695]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - position: [0.5538203111805947, 0.4199252351738468, 1.462326455147695]
          orientation: [0, 0, -0.2455407272247466, 0.9693862755753987]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - position: [0.6626753304586066, -0.01206361722082233, 1.462326455147695]
          orientation: [0, 0, -0.2415979612446247, 0.9703764347522259]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitive_poses:
        - position: [1.048177011486099, 0.4330444497952206, 1.462326455147695]
          orientation: [0, 0, 0.3734819460241021, 0.9276374485724743]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1136228043923237, 0.9935239596114549]
          position: [1.269562886907765, 1.225559175573682, 0.9123264551476946]
    - primitive_poses:
        - position: [0.392801141928122, 1.022362614234047, 0.9123264551476946]
          orientation: [0, 0, 0.1136228043923237, 0.9935239596114549]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [1.65337861388263, -0.4305463427211991, 0.9123264551476946]
          orientation: [0, 0, 0.1136228043923237, 0.9935239596114549]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [0.7766168689029876, -0.6337429040608339, 0.9123264551476946]
          orientation: [0, 0, 0.1136228043923237, 0.9935239596114549]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [1.023089877905376, 0.2959081357564238, 1.262326455147694]
          orientation: [0, 0, 0.1136228043923237, 0.9935239596114549]
name: ""