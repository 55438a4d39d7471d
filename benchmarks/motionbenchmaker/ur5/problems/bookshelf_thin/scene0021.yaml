robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.3517301911864842, 1.043455341334058, 0.4400000000000001]
          orientation: [0, 0, 0.4203761296692202, 0.9073499377882424]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.4203761296692202, 0.9073499377882424]
          position: [0.4317982608538993, 0.5823339738332556, 1.44]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3038132248231751, 0.6908091648169101, 0.4400000000000001]
          orientation: [0, 0, 0.4203761296692202, 0.9073499377882424]
      id: Can2
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.4203761296692202, 0.9073499377882424]
          position: [0.8472747144335053, 0.6234508746617171, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4203761296692202, 0.9073499377882424]
          position: [0.7218493689494228, 0.3364978173459497, 0.6900000000000001]
    - primitive_poses:
        - position: [0.4295615565156605, 0.97748847145269, 0.9400000000000001]
          orientation: [0, 0, 0.4203761296692202, 0.9073499377882424]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.3309978295522918, 0.6677685400590424, 0.9400000000000001]
          orientation: [0, 0, 0.4203761296692202, 0.9073499377882424]
    - primitive_poses:
        - position: [0.9120608058796884, 0.568540676870921, 1.19]
          orientation: [0, 0, 0.4203761296692202, 0.9073499377882424]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4203761296692202, 0.9073499377882424]
          position: [0.5311800101990584, 0.498101827835204, 1.19]
    - primitive_poses:
        - position: [0.4481218046493035, 0.9617575194332865, 1.44]
          orientation: [0, 0, 0.4203761296692202, 0.9073499377882424]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.42037612966922, 0.9073499377882424]
          position: [1.17660199187323, 0.6064982506661074, 0.82]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
      primitive_poses:
        - orientation: [0, 0, 0.42037612966922, 0.9073499377882424]
          position: [0.4137454816671721, 1.253066069874762, 0.82]
    - primitive_poses:
        - position: [0.7886613003480372, 0.1487843445424727, 0.82]
          orientation: [0, 0, 0.42037612966922, 0.9073499377882424]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.02580479014197934, 0.7953521637511269, 0.82]
          orientation: [0, 0, 0.42037612966922, 0.9073499377882424]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.42037612966922, 0.9073499377882424]
          position: [0.6012033910076044, 0.7009252072086173, 0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.42037612966922, 0.9073499377882424]
          position: [0.6012033910076044, 0.7009252072086173, 0.85]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.6012033910076044, 0.7009252072086173, 0.6]
          orientation: [0, 0, 0.42037612966922, 0.9073499377882424]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.42037612966922, 0.9073499377882424]
          position: [0.6012033910076044, 0.7009252072086173, 1.1]
    - id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.42037612966922, 0.9073499377882424]
          position: [0.6012033910076044, 0.7009252072086173, 1.35]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6012033910076044, 0.7009252072086173, 1.6]
          orientation: [0, 0, 0.42037612966922, 0.9073499377882424]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.42037612966922, 0.9073499377882424]
          position: [0.6012033910076044, 0.7009252072086173, 0.9]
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
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]