world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9614836146754108, 0.2748622540668447]
          position: [-1.060861577260755, 0.1743138499029218, 0.4400000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.9614836146754108, 0.2748622540668447]
          position: [-0.690521416532508, 0.2015246745627883, 1.44]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.9614836146754108, 0.2748622540668447]
          position: [-0.7504741191623623, 0.1052351436961897, 0.4400000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.9614836146754108, 0.2748622540668447]
          position: [-0.69644127512984, 0.7596062285817176, 0.6900000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9614836146754108, 0.2748622540668447]
          position: [-0.4353163854777723, 0.6114073260050841, 0.6900000000000001]
      id: Can4
    - primitive_poses:
        - position: [-0.9860531819096813, 0.2944629837578315, 0.9400000000000001]
          orientation: [0, 0, 0.9614836146754108, 0.2748622540668447]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.7275998792549264, 0.1419732678007107, 0.9400000000000001]
          orientation: [0, 0, 0.9614836146754108, 0.2748622540668447]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9614836146754108, 0.2748622540668447]
          position: [-0.6251849940111716, 0.8740503416782703, 1.19]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.3917856878198064, 0.6813216129665868, 1.19]
          orientation: [0, 0, 0.9614836146754108, 0.2748622540668447]
    - primitive_poses:
        - position: [-1.003961135188945, 0.2657011707885757, 1.44]
          orientation: [0, 0, 0.9614836146754108, 0.2748622540668447]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.7575859820922686, 1.039795155636675, 0.82]
          orientation: [0, 0, 0.9614836146754107, 0.2748622540668446]
    - primitive_poses:
        - position: [-1.28613708924831, 0.1908936730580882, 0.82]
          orientation: [0, 0, 0.9614836146754107, 0.2748622540668446]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.2482450925451164, 0.72266449134305, 0.82]
          orientation: [0, 0, 0.9614836146754107, 0.2748622540668446]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.776796199701158, -0.1262369912355369, 0.82]
          orientation: [0, 0, 0.9614836146754107, 0.2748622540668446]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9614836146754107, 0.2748622540668446]
          position: [-0.7671910908967133, 0.4567790822005691, 0.35]
    - primitive_poses:
        - position: [-0.7671910908967133, 0.4567790822005691, 0.85]
          orientation: [0, 0, 0.9614836146754107, 0.2748622540668446]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7671910908967133, 0.4567790822005691, 0.6]
          orientation: [0, 0, 0.9614836146754107, 0.2748622540668446]
    - primitive_poses:
        - position: [-0.7671910908967133, 0.4567790822005691, 1.1]
          orientation: [0, 0, 0.9614836146754107, 0.2748622540668446]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7671910908967133, 0.4567790822005691, 1.35]
          orientation: [0, 0, 0.9614836146754107, 0.2748622540668446]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7671910908967133, 0.4567790822005691, 1.6]
          orientation: [0, 0, 0.9614836146754107, 0.2748622540668446]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.9614836146754107, 0.2748622540668446]
          position: [-0.7671910908967133, 0.4567790822005691, 0.9]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: ur5_robotiq85
name: ""