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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - position: [-1.141625467546941, 0.5531932726298433, 0.4400000000000001]
          orientation: [0, 0, 0.9352151324733853, 0.3540800135460749]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9352151324733853, 0.3540800135460749]
          position: [-0.8543660326932427, 0.4251971544429159, 1.44]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.9352151324733853, 0.3540800135460749]
          position: [-0.8247270404580423, 0.4587284217386768, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9352151324733853, 0.3540800135460749]
          position: [-0.7879624278983125, 0.9533003282606182, 0.6900000000000001]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.9352151324733853, 0.3540800135460749]
          position: [-0.5970102309730114, 0.7163496372640835, 0.6900000000000001]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9352151324733853, 0.3540800135460749]
          position: [-1.010999957589594, 0.7009728885920542, 0.9400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      primitive_poses:
        - position: [-0.7318297723241727, 0.5638252180171719, 0.9400000000000001]
          orientation: [0, 0, 0.9352151324733853, 0.3540800135460749]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.9352151324733853, 0.3540800135460749]
          position: [-0.7231964906832284, 1.026571508845506, 1.19]
    - primitive_poses:
        - orientation: [0, 0, 0.9352151324733853, 0.3540800135460749]
          position: [-0.5516641318939084, 0.7676507124482674, 1.19]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
      primitive_poses:
        - position: [-1.107773223172559, 0.5914910880775202, 1.44]
          orientation: [0, 0, 0.9352151324733853, 0.3540800135460749]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.9352151324733852, 0.3540800135460749]
          position: [-0.731588195189409, 1.319063957371859, 0.82]
      id: leg_bl
    - primitive_poses:
        - position: [-1.39387016873875, 0.5698092693574364, 0.82]
          orientation: [0, 0, 0.9352151324733852, 0.3540800135460749]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fl
      primitive_poses:
        - position: [-0.2820353823807553, 0.9216947732422548, 0.82]
          orientation: [0, 0, 0.9352151324733852, 0.3540800135460749]
    - id: leg_fr
      primitive_poses:
        - position: [-0.9443173559300961, 0.1724400852278318, 0.82]
          orientation: [0, 0, 0.9352151324733852, 0.3540800135460749]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitive_poses:
        - position: [-0.8379527755597526, 0.7457520212998455, 0.35]
          orientation: [0, 0, 0.9352151324733852, 0.3540800135460749]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.8379527755597526, 0.7457520212998455, 0.85]
          orientation: [0, 0, 0.9352151324733852, 0.3540800135460749]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9352151324733852, 0.3540800135460749]
          position: [-0.8379527755597526, 0.7457520212998455, 0.6]
      id: shelf_middle_bottom
    - primitive_poses:
        - orientation: [0, 0, 0.9352151324733852, 0.3540800135460749]
          position: [-0.8379527755597526, 0.7457520212998455, 1.1]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_top
    - primitive_poses:
        - position: [-0.8379527755597526, 0.7457520212998455, 1.35]
          orientation: [0, 0, 0.9352151324733852, 0.3540800135460749]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.9352151324733852, 0.3540800135460749]
          position: [-0.8379527755597526, 0.7457520212998455, 1.6]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.8379527755597526, 0.7457520212998455, 0.9]
          orientation: [0, 0, 0.9352151324733852, 0.3540800135460749]
name: ""