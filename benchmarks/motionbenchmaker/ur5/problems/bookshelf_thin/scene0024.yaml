fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: ur5_robotiq85
name: ""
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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [-0.7740865786256729, 0.7795534654640748, 0.4400000000000001]
          orientation: [0, 0, 0.9147151505919463, 0.4040992369178061]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitive_poses:
        - position: [-0.5846387585793072, 0.5463178793651584, 1.44]
          orientation: [0, 0, 0.9147151505919463, 0.4040992369178061]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.9147151505919463, 0.4040992369178061]
          position: [-0.5879857486415184, 0.5432690820973884, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.9147151505919463, 0.4040992369178061]
          position: [-0.3808361387312121, 1.137768113375969, 0.6900000000000001]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9147151505919463, 0.4040992369178061]
          position: [-0.2276796680290554, 0.8714744767099076, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.9147151505919463, 0.4040992369178061]
          position: [-0.9604460660145104, 0.6097972709689088, 0.9400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.9147151505919463, 0.4040992369178061]
          position: [-0.6358961941596689, 0.499627113439471, 0.9400000000000001]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9147151505919463, 0.4040992369178061]
          position: [-0.6593584859299864, 0.8840601084613924, 1.19]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9147151505919463, 0.4040992369178061]
          position: [-0.2405910385511578, 0.8597134166412244, 1.19]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.029276393011692, 0.5470992321375396, 1.44]
          orientation: [0, 0, 0.9147151505919463, 0.4040992369178061]
    - primitive_poses:
        - position: [-0.4643826517244782, 1.33220163842527, 0.82]
          orientation: [0, 0, 0.9147151505919462, 0.4040992369178061]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [-1.203654040427201, 0.658794024980376, 0.82]
          orientation: [0, 0, 0.9147151505919462, 0.4040992369178061]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9147151505919462, 0.4040992369178061]
          position: [-0.0603380836575419, 0.8886388052036357, 0.82]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.7996094723602649, 0.215231191758742, 0.82]
          orientation: [0, 0, 0.9147151505919462, 0.4040992369178061]
    - primitive_poses:
        - position: [-0.6319960620423715, 0.7737164150920058, 0.35]
          orientation: [0, 0, 0.9147151505919462, 0.4040992369178061]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9147151505919462, 0.4040992369178061]
          position: [-0.6319960620423715, 0.7737164150920058, 0.85]
    - primitive_poses:
        - position: [-0.6319960620423715, 0.7737164150920058, 0.6]
          orientation: [0, 0, 0.9147151505919462, 0.4040992369178061]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6319960620423715, 0.7737164150920058, 1.1]
          orientation: [0, 0, 0.9147151505919462, 0.4040992369178061]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9147151505919462, 0.4040992369178061]
          position: [-0.6319960620423715, 0.7737164150920058, 1.35]
    - primitive_poses:
        - position: [-0.6319960620423715, 0.7737164150920058, 1.6]
          orientation: [0, 0, 0.9147151505919462, 0.4040992369178061]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.6319960620423715, 0.7737164150920058, 0.9]
          orientation: [0, 0, 0.9147151505919462, 0.4040992369178061]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]