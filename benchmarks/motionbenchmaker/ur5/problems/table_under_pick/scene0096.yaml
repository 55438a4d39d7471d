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
        - orientation: [0, 0, 0.09413686838956459, 0.9955592649409707]
          position: [0.8754951250213554, 0.1048957725593117, 1.280848064881103]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.7656773040480959, 0.4408872734558845, 1.330848064881103]
          orientation: [0, 0, -0.4521736142690197, 0.8919299426294041]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.542496412018481, 0.8400581187912386]
          position: [1.418535019833558, 0.08650467093783742, 1.330848064881103]
      id: Object1
    - id: Object2
      primitive_poses:
        - position: [1.134545504497638, -0.1024886763464277, 1.380848064881103]
          orientation: [0, 0, -0.5664849279023605, 0.8240721002797373]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3537479850338208, 0.9353407737741961]
          position: [0.5451025360691822, 0.2988576139712091, 1.380848064881103]
      id: Object3
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.6601363336151156, -0.1927829111278485, 1.380848064881103]
          orientation: [0, 0, -0.5099638695863484, 0.860195821726959]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.5930392545274946, 0.805173548118338]
          position: [0.9988373035421287, 0.2545718862139763, 1.380848064881103]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.09413686838956459, 0.9955592649409707]
          position: [1.339806282107251, 1.030420813805087, 0.830848064881103]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.4557574320896006, 0.8617269171091191, 0.830848064881103]
          orientation: [0, 0, 0.09413686838956459, 0.9955592649409707]
    - primitive_poses:
        - orientation: [0, 0, 0.09413686838956459, 0.9955592649409707]
          position: [1.658450309199635, -0.639449236228253, 0.830848064881103]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.7744014591819839, -0.8081431329242207, 0.830848064881103]
          orientation: [0, 0, 0.09413686838956459, 0.9955592649409707]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - position: [1.057103870644617, 0.111138840440433, 1.180848064881103]
          orientation: [0, 0, 0.09413686838956459, 0.9955592649409707]
name: ""
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]