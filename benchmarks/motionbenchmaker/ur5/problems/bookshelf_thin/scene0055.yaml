name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9821089551472929, 0.3510635073584409, 0.4400000000000001]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370744]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
      primitive_poses:
        - position: [0.7071525449769331, 0.2167342941410958, 1.44]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370744]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.1275716136181176, 0.9918293620370744]
          position: [0.6687491615044771, 0.3635516662706468, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.1275716136181176, 0.9918293620370744]
          position: [1.077638933706925, -0.01415067804730505, 0.6900000000000001]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.1275716136181176, 0.9918293620370744]
          position: [0.8233803618994759, -0.2276083940796252, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.1275716136181176, 0.9918293620370744]
          position: [0.9535596316193016, 0.4602084908847582, 0.9400000000000001]
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.1275716136181176, 0.9918293620370744]
          position: [0.6900918905034612, 0.281957725779663, 0.9400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.061822760093391, 0.04631506317440721, 1.19]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370744]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7371751391128151, 0.101956949621343, 1.19]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370744]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9812925372639268, 0.3541846992263752, 1.44]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370744]
    - primitive_poses:
        - position: [1.333594099028154, -0.2023445692239455, 0.82]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370743]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [1.080535554730359, 0.765106397573794, 0.82]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370743]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.1275716136181176, 0.9918293620370743]
          position: [0.7531235189495104, -0.3541796958026228, 0.82]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5000649746517148, 0.6132712709951167, 0.82]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370743]
    - primitive_poses:
        - position: [0.9168295368399345, 0.2054633508855856, 0.35]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370743]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.1275716136181176, 0.9918293620370743]
          position: [0.9168295368399345, 0.2054633508855856, 0.85]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1275716136181176, 0.9918293620370743]
          position: [0.9168295368399345, 0.2054633508855856, 0.6]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9168295368399345, 0.2054633508855856, 1.1]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370743]
    - primitive_poses:
        - position: [0.9168295368399345, 0.2054633508855856, 1.35]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370743]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.9168295368399345, 0.2054633508855856, 1.6]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370743]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.9168295368399345, 0.2054633508855856, 0.9]
          orientation: [0, 0, 0.1275716136181176, 0.9918293620370743]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
robot_model_name: ur5_robotiq85