robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.4469994908478894, 0.894534211297549]
          position: [0.6407445789567118, 0.7483060078846973, 1.21539366120026]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - id: Cube
      primitive_poses:
        - position: [0.1232582555322678, 0.9333404866728148, 1.26539366120026]
          orientation: [0, 0, 0.2174496094765569, 0.9760715482681037]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [0.82918258844408, 1.148058769766232, 1.26539366120026]
          orientation: [0, 0, -0.161078059660164, 0.9869416693483546]
      id: Object1
    - primitive_poses:
        - position: [0.9327874752543663, 0.8321062084278266, 1.31539366120026]
          orientation: [0, 0, 0.4713497385921058, 0.8819463838177205]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.2620580684358774, 0.9650521067629755]
          position: [0.3042157992919458, 0.8161653383537362, 1.31539366120026]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.6556136523977435, 0.7550965095864841]
          position: [0.7171715889974508, 0.4514208442969089, 1.31539366120026]
    - primitive_poses:
        - orientation: [0, 0, 0.1638151649192121, 0.9864910500062793]
          position: [0.5251781060364101, 1.162850962260568, 1.31539366120026]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [0.2981181500219151, 1.780359401257078, 0.76539366120026]
          orientation: [0, 0, 0.4469994908478893, 0.894534211297549]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.4469994908478893, 0.894534211297549]
          position: [-0.2422264693051952, 1.060617994664237, 0.76539366120026]
    - primitive_poses:
        - position: [1.657629695808391, 0.7597084536392027, 0.76539366120026]
          orientation: [0, 0, 0.4469994908478893, 0.894534211297549]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [1.117285076481281, 0.03996704704636211, 0.76539366120026]
          orientation: [0, 0, 0.4469994908478893, 0.894534211297549]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.7077016132515982, 0.9101632241517198, 1.11539366120026]
          orientation: [0, 0, 0.4469994908478893, 0.894534211297549]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]