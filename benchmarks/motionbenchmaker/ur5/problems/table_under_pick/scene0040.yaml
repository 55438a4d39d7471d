world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [-0.6399754084335687, 0.6908896639049784, 1.280371726487514]
          orientation: [0, 0, 0.9204530354036184, 0.3908531816632244]
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.998855297932616, 0.04783402337191783]
          position: [-0.7953342385680212, 0.3727447094954868, 1.330371726487514]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9886256302424856, 0.1503973511324197]
          position: [-1.014779017237428, 1.048350595994644, 1.330371726487514]
    - primitive_poses:
        - orientation: [-0, -0, -0.9998178565611475, 0.0190854316553954]
          position: [-0.7261313005433169, 0.985948072816256, 1.380371726487514]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitive_poses:
        - position: [-0.6423221580647199, 0.4204530157922628, 1.380371726487514]
          orientation: [0, 0, 0.9358748778843179, 0.3523325317722072]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9640156145859142, 0.2658456221842715]
          position: [-0.410788294488734, 0.7485917504751233, 1.380371726487514]
      id: Object4
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [-0, -0, -0.9790886579141745, 0.2034340186493421]
          position: [-0.9335932983706682, 0.6118798305148374, 1.380371726487514]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.9204530354036184, 0.3908531816632242]
          position: [-1.725650431069114, 0.5576075687808478, 0.8303717264875137]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [-1.100629608378391, -0.08996402664549019, 0.8303717264875137]
          orientation: [0, 0, 0.9204530354036184, 0.3908531816632242]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.9204530354036184, 0.3908531816632242]
          position: [-0.5024596397082531, 1.738202456085546, 0.8303717264875137]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.1225611829824695, 1.090630860659208, 0.8303717264875137]
          orientation: [0, 0, 0.9204530354036184, 0.3908531816632242]
    - primitive_poses:
        - position: [-0.8015446240433219, 0.8241192147200278, 1.180371726487514]
          orientation: [0, 0, 0.9204530354036184, 0.3908531816632242]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
name: ""