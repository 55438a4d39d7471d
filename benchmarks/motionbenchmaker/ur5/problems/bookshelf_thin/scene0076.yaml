fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
          position: [0.4442711312644986, 1.041023642007969, 0.4400000000000001]
      id: Can1
    - primitive_poses:
        - position: [0.2842104649280456, 0.7872882797383205, 1.44]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.1583459887983782, 0.8660858054351249, 0.4400000000000001]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
          position: [1.020678094651001, 0.6801637401046455, 0.6900000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
          position: [0.7162760198264945, 0.5167933973718281, 0.6900000000000001]
      id: Can4
    - primitive_poses:
        - orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
          position: [0.5236646842387935, 0.9913192637510921, 0.9400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - primitive_poses:
        - position: [0.419415630517469, 0.702643010179517, 0.9400000000000001]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      primitive_poses:
        - position: [0.7095117548957877, 0.8749696011927417, 1.19]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8681197656419429, 0.421731535353943, 1.19]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5507988441815074, 0.9743319077385466, 1.44]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.188877944470711, 0.8108230846754982, 0.82]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.3412800853431951, 1.341462198577265, 0.82]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8704944761296506, 0.3022643691989889, 0.82]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.02289661700213488, 0.8329034831007556, 0.82]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6058872807364228, 0.8218632838881269, 0.35]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6058872807364228, 0.8218632838881269, 0.85]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6058872807364228, 0.8218632838881269, 0.6]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6058872807364228, 0.8218632838881269, 1.1]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6058872807364228, 0.8218632838881269, 1.35]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6058872807364228, 0.8218632838881269, 1.6]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6058872807364228, 0.8218632838881269, 0.9]
          orientation: [0, 0, 0.4844382757886876, 0.8748254437034187]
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