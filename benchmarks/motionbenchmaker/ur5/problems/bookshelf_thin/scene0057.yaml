fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.3848960041387448, 1.034822847040973, 0.4400000000000001]
          orientation: [0, 0, 0.4543478057076523, 0.890824377444085]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4543478057076523, 0.890824377444085]
          position: [0.4227081665133157, 0.6367924789074937, 1.44]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - id: Can2
      primitive_poses:
        - position: [0.187540317861987, 0.8073638883412305, 0.4400000000000001]
          orientation: [0, 0, 0.4543478057076523, 0.890824377444085]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitive_poses:
        - position: [1.007022432138883, 0.5835835204130623, 0.6900000000000001]
          orientation: [0, 0, 0.4543478057076523, 0.890824377444085]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - position: [0.8201304931562095, 0.3485350203106747, 0.6900000000000001]
          orientation: [0, 0, 0.4543478057076523, 0.890824377444085]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.4543478057076523, 0.890824377444085]
          position: [0.471369579042332, 0.9721020302513117, 0.9400000000000001]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.3376250448801463, 0.6985047752916353, 0.9400000000000001]
          orientation: [0, 0, 0.4543478057076523, 0.890824377444085]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4543478057076523, 0.890824377444085]
          position: [0.953023815349765, 0.6227496744005839, 1.19]
    - primitive_poses:
        - position: [0.7136554086415717, 0.4257632865868411, 1.19]
          orientation: [0, 0, 0.4543478057076523, 0.890824377444085]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4543478057076523, 0.890824377444085]
          position: [0.39085331571322, 1.030501903351086, 1.44]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.206442083567534, 0.6860106031106195, 0.82]
          orientation: [0, 0, 0.4543478057076521, 0.890824377444085]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_bl
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.3969538812423234, 1.273146746007903, 0.82]
          orientation: [0, 0, 0.4543478057076521, 0.890824377444085]
      id: leg_br
    - id: leg_fl
      primitive_poses:
        - position: [0.8541603978291641, 0.200317681715493, 0.82]
          orientation: [0, 0, 0.4543478057076521, 0.890824377444085]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4543478057076521, 0.890824377444085]
          position: [0.04467219550395335, 0.787453824612776, 0.82]
    - primitive_poses:
        - position: [0.6255571395357437, 0.7367322138616977, 0.35]
          orientation: [0, 0, 0.4543478057076521, 0.890824377444085]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_bottom
    - primitive_poses:
        - position: [0.6255571395357437, 0.7367322138616977, 0.85]
          orientation: [0, 0, 0.4543478057076521, 0.890824377444085]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6255571395357437, 0.7367322138616977, 0.6]
          orientation: [0, 0, 0.4543478057076521, 0.890824377444085]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4543478057076521, 0.890824377444085]
          position: [0.6255571395357437, 0.7367322138616977, 1.1]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6255571395357437, 0.7367322138616977, 1.35]
          orientation: [0, 0, 0.4543478057076521, 0.890824377444085]
    - primitive_poses:
        - position: [0.6255571395357437, 0.7367322138616977, 1.6]
          orientation: [0, 0, 0.4543478057076521, 0.890824377444085]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6255571395357437, 0.7367322138616977, 0.9]
          orientation: [0, 0, 0.4543478057076521, 0.890824377444085]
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
name: ""