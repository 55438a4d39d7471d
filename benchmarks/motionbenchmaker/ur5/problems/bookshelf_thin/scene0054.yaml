robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9951921809324311, 0.09794142642902164]
          position: [-1.235407543922464, -0.200230656503379, 0.4400000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9951921809324311, 0.09794142642902164]
          position: [-0.8757796183886322, 0.07025335986383233, 1.44]
      id: Can10
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9951921809324311, 0.09794142642902164]
          position: [-0.901978401920425, -0.06156163878595801, 0.4400000000000001]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, 0.9951921809324311, 0.09794142642902164]
          position: [-1.06448926806492, 0.6597173740624884, 0.6900000000000001]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.8408874055303057, 0.2458079609096079, 0.6900000000000001]
          orientation: [0, 0, 0.9951921809324311, 0.09794142642902164]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - id: Can5
      primitive_poses:
        - position: [-1.165572607847434, 0.1511326803961152, 0.9400000000000001]
          orientation: [0, 0, 0.9951921809324311, 0.09794142642902164]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9951921809324311, 0.09794142642902164]
          position: [-0.928772644220472, -0.1963725932074427, 0.9400000000000001]
      id: Can6
    - primitive_poses:
        - position: [-1.117397461064715, 0.3935182438483834, 1.19]
          orientation: [0, 0, 0.9951921809324311, 0.09794142642902164]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.7781875107214222, 0.5612724762580206, 1.19]
          orientation: [0, 0, 0.9951921809324311, 0.09794142642902164]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.163011220304731, 0.1640198930818967, 1.44]
          orientation: [0, 0, 0.9951921809324311, 0.09794142642902164]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.250481359409312, 0.7498788483310864, 0.82]
          orientation: [0, 0, 0.9951921809324311, 0.09794142642902161]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.445422442952374, -0.2309361056470109, 0.82]
          orientation: [0, 0, 0.9951921809324311, 0.09794142642902161]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.9951921809324311, 0.09794142642902161]
          position: [-0.6619923870224534, 0.6329141982052489, 0.82]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.8569334705655158, -0.3479007557728484, 0.82]
          orientation: [0, 0, 0.9951921809324311, 0.09794142642902161]
    - primitive_poses:
        - orientation: [0, 0, 0.9951921809324311, 0.09794142642902161]
          position: [-1.053707414987414, 0.200989046279119, 0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-1.053707414987414, 0.200989046279119, 0.85]
          orientation: [0, 0, 0.9951921809324311, 0.09794142642902161]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-1.053707414987414, 0.200989046279119, 0.6]
          orientation: [0, 0, 0.9951921809324311, 0.09794142642902161]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-1.053707414987414, 0.200989046279119, 1.1]
          orientation: [0, 0, 0.9951921809324311, 0.09794142642902161]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9951921809324311, 0.09794142642902161]
          position: [-1.053707414987414, 0.200989046279119, 1.35]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9951921809324311, 0.09794142642902161]
          position: [-1.053707414987414, 0.200989046279119, 1.6]
    - primitive_poses:
        - position: [-1.053707414987414, 0.200989046279119, 0.9]
          orientation: [0, 0, 0.9951921809324311, 0.09794142642902161]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
name: ""