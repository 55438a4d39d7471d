world:
  collision_objects:
    - primitive_poses:
        - position: [-0.202411357738178, 0.8578780530247352, 1.296985356623699]
          orientation: [0, 0, 0.7596567403434714, 0.6503242551610171]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.5611767747150682, 0.6606434340331792, 1.3469853566237]
          orientation: [-0, -0, -0.99924731066719, 0.03879190797561174]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, 0.7933411959638323, 0.6087772554774665]
          position: [-0.2859782793880435, 1.398036592677657, 1.3469853566237]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.6132829524023269, 0.789863292154209]
          position: [-0.1285212971128464, 1.142224070084471, 1.396985356623699]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9990544782907107, 0.04347584855153212]
          position: [-0.3901707666380666, 0.5283682370579516, 1.396985356623699]
      id: Object3
    - primitive_poses:
        - position: [0.1234945982120536, 0.6646812237961018, 1.396985356623699]
          orientation: [-0, -0, -0.9996157343728561, 0.02771973293911006]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.8988553081696892, 0.4382455190588639]
          position: [-0.3299619550064038, 1.024445685390027, 1.396985356623699]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitive_poses:
        - position: [-1.130532823836861, 1.362488931118363, 0.8469853566236994]
          orientation: [0, 0, 0.7596567403434714, 0.6503242551610171]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.9917917701681785, 0.4732471642029169, 0.8469853566236994]
          orientation: [0, 0, 0.7596567403434714, 0.6503242551610171]
      id: table_leg_left_front
    - primitive_poses:
        - position: [0.5491460692256467, 1.624555365825875, 0.8469853566236994]
          orientation: [0, 0, 0.7596567403434714, 0.6503242551610171]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.6878871228943296, 0.7353135989104292, 0.8469853566236994]
          orientation: [0, 0, 0.7596567403434714, 0.6503242551610171]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-0.2213228504712658, 1.048901265014396, 1.196985356623699]
          orientation: [0, 0, 0.7596567403434714, 0.6503242551610171]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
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
robot_model_name: ur5_robotiq85
name: ""