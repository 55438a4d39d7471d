world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6103053287667689, 0.7921662740099999]
          position: [-0.05533684061464957, 1.062351674056023, 0.4400000000000001]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6103053287667689, 0.7921662740099999]
          position: [0.02641467689640818, 0.7305259501522832, 1.44]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.1565358191918903, 0.7787844264750159, 0.4400000000000001]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099999]
      id: Can2
    - primitive_poses:
        - position: [0.5345199179725563, 0.9067599209495103, 0.6900000000000001]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.6103053287667689, 0.7921662740099999]
          position: [0.6087886096463923, 0.5769080084385441, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6103053287667689, 0.7921662740099999]
          position: [-0.08740735642447751, 1.07081119868677, 0.9400000000000001]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.0348820776954679, 0.7282924286821949, 0.9400000000000001]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099999]
    - primitive_poses:
        - position: [0.3022865810017655, 0.9680181696734991, 1.19]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099999]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.5673425460265381, 0.5878406045376762, 1.19]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099999]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1283876842007876, 1.081620943508322, 1.44]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099999]
      id: Can9
    - id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.6103053287667689, 0.7921662740099998]
          position: [0.7855158301455712, 1.047393434856319, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.6103053287667689, 0.7921662740099998]
          position: [-0.1814107664496675, 1.302448246214092, 0.82]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.6324829433309077, 0.4672374768991758, 0.82]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099998]
    - primitive_poses:
        - position: [-0.3344436532643311, 0.7222922882569482, 0.82]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099998]
      id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2255360884406201, 0.8848428615566336, 0.35]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099998]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6103053287667689, 0.7921662740099998]
          position: [0.2255360884406201, 0.8848428615566336, 0.85]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2255360884406201, 0.8848428615566336, 0.6]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099998]
    - primitive_poses:
        - position: [0.2255360884406201, 0.8848428615566336, 1.1]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099998]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.6103053287667689, 0.7921662740099998]
          position: [0.2255360884406201, 0.8848428615566336, 1.35]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2255360884406201, 0.8848428615566336, 1.6]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099998]
    - primitive_poses:
        - position: [0.2255360884406201, 0.8848428615566336, 0.9]
          orientation: [0, 0, 0.6103053287667689, 0.7921662740099998]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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
name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: ur5_robotiq85