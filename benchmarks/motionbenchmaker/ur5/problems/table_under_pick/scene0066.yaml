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
name: ""
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.9718972422120631, 0.2354055024433081]
          position: [-0.6783308463630107, 0.4352135171600842, 1.270624362974678]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [-0.8215809453103724, 0.12545308361063, 1.320624362974678]
          orientation: [0, 0, 0.9088802548098418, 0.4170571692427755]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [-1.018182924482637, 0.6895056226029678, 1.320624362974678]
          orientation: [0, 0, 0.6361715476544784, 0.7715476407551939]
      id: Object1
    - primitive_poses:
        - position: [-0.7424152643689333, 0.8047556600062695, 1.370624362974678]
          orientation: [-0, -0, -0.998236285458228, 0.05936597000436617]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.9633747445175251, 0.268158724687065]
          position: [-0.601654778554324, 0.1681998470156976, 1.370624362974678]
      id: Object3
    - primitive_poses:
        - position: [-0.4267004402650321, 0.4816940326296654, 1.370624362974678]
          orientation: [0, 0, 0.9971369852170727, 0.07561635214824405]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [-1.023656283515046, 0.3008458196613307, 1.370624362974678]
          orientation: [0, 0, 0.8286365594956493, 0.5597869704335867]
      id: Object5
    - primitive_poses:
        - orientation: [0, 0, 0.9718972422120631, 0.2354055024433081]
          position: [-1.637205326251472, -0.008225656911917817, 0.8206243629746776]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9718972422120631, 0.2354055024433081]
          position: [-0.8369536772965269, -0.4200475824390709, 0.8206243629746776]
    - id: table_leg_right_back
      primitive_poses:
        - position: [-0.8593194669224045, 1.503360791114088, 0.8206243629746776]
          orientation: [0, 0, 0.9718972422120631, 0.2354055024433081]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.9718972422120631, 0.2354055024433081]
          position: [-0.05906781796745972, 1.091538865586935, 0.8206243629746776]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9718972422120631, 0.2354055024433081]
          position: [-0.8481365721094656, 0.5416566043375088, 1.170624362974678]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world