fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.1444931686024054, 1.171645105921387, 0.4400000000000001]
          orientation: [0, 0, 0.6579829596990501, 0.7530328178410809]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.6579829596990501, 0.7530328178410809]
          position: [-0.04432385167652352, 0.8553531810632269, 1.44]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6579829596990501, 0.7530328178410809]
          position: [-0.05584035992459484, 0.8569118203551468, 0.4400000000000001]
      id: Can2
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [0.3702345063887721, 1.101982082928791, 0.6900000000000001]
          orientation: [0, 0, 0.6579829596990501, 0.7530328178410809]
    - primitive_poses:
        - orientation: [0, 0, 0.6579829596990501, 0.7530328178410809]
          position: [0.559059986122791, 0.7736914709818807, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6579829596990501, 0.7530328178410809]
          position: [-0.0695810865222993, 1.161506536829568, 0.9400000000000001]
      id: Can5
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6579829596990501, 0.7530328178410809]
          position: [-0.1879822483792237, 0.8747958469209571, 0.9400000000000001]
      id: Can6
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.6579829596990501, 0.7530328178410809]
          position: [0.472509441762288, 1.088140236996155, 1.19]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.3452487950380443, 0.802628585973544, 1.19]
          orientation: [0, 0, 0.6579829596990501, 0.7530328178410809]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6579829596990501, 0.7530328178410809]
          position: [0.09434632312572526, 1.139320671444298, 1.44]
      id: Can9
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.65798295969905, 0.7530328178410809]
          position: [0.682420260820951, 1.261554364966046, 0.82]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.65798295969905, 0.7530328178410809]
          position: [-0.3085452636462289, 1.395671214457403, 0.82]
      id: leg_br
    - primitive_poses:
        - orientation: [0, 0, 0.65798295969905, 0.7530328178410809]
          position: [0.6019501511261367, 0.6669750502857381, 0.82]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.65798295969905, 0.7530328178410809]
          position: [-0.3890153733410432, 0.8010918997770951, 0.82]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1467024437399539, 1.031323132371571, 0.35]
          orientation: [0, 0, 0.65798295969905, 0.7530328178410809]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1467024437399539, 1.031323132371571, 0.85]
          orientation: [0, 0, 0.65798295969905, 0.7530328178410809]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1467024437399539, 1.031323132371571, 0.6]
          orientation: [0, 0, 0.65798295969905, 0.7530328178410809]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1467024437399539, 1.031323132371571, 1.1]
          orientation: [0, 0, 0.65798295969905, 0.7530328178410809]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.65798295969905, 0.7530328178410809]
          position: [0.1467024437399539, 1.031323132371571, 1.35]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1467024437399539, 1.031323132371571, 1.6]
          orientation: [0, 0, 0.65798295969905, 0.7530328178410809]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.1467024437399539, 1.031323132371571, 0.9]
          orientation: [0, 0, 0.65798295969905, 0.7530328178410809]
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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