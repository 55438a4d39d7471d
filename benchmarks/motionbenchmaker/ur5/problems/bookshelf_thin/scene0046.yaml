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
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [-0.433957708711922, 1.125738542384666, 0.4400000000000001]
          orientation: [0, 0, 0.7244638145946041, 0.689312832713156]
    - primitive_poses:
        - position: [-0.4451723003936534, 0.824809400605949, 1.44]
          orientation: [0, 0, 0.7244638145946041, 0.689312832713156]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
    - id: Can2
      primitive_poses:
        - position: [-0.2172706095670497, 0.8361491316521008, 0.4400000000000001]
          orientation: [0, 0, 0.7244638145946041, 0.689312832713156]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.7244638145946041, 0.689312832713156]
          position: [0.279321448818415, 1.161229256726815, 0.6900000000000001]
      id: Can3
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.7244638145946041, 0.689312832713156]
          position: [0.06717080105007114, 0.8503021161389084, 0.6900000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.7244638145946041, 0.689312832713156]
          position: [-0.0909182476233574, 1.142807196912205, 0.9400000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.7244638145946041, 0.689312832713156]
          position: [-0.4194531992338071, 0.8260891089259865, 0.9400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitive_poses:
        - position: [0.4171150416959704, 1.168085468619966, 1.19]
          orientation: [0, 0, 0.7244638145946041, 0.689312832713156]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.3091927603401048, 0.8623444310320426, 1.19]
          orientation: [0, 0, 0.7244638145946041, 0.689312832713156]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.2715300328256845, 1.133820475222992, 1.44]
          orientation: [0, 0, 0.7244638145946041, 0.689312832713156]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.724463814594604, 0.689312832713156]
          position: [0.4608314072867615, 1.370508092948589, 0.82]
      id: leg_bl
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.5379330011860088, 1.32081245563466, 0.82]
          orientation: [0, 0, 0.724463814594604, 0.689312832713156]
    - primitive_poses:
        - orientation: [0, 0, 0.724463814594604, 0.689312832713156]
          position: [0.4906487896751189, 0.771249447864927, 0.82]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [-0.5081156187976512, 0.7215538105509977, 0.82]
          orientation: [0, 0, 0.724463814594604, 0.689312832713156]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [-0.02364210575544493, 1.046030951749793, 0.35]
          orientation: [0, 0, 0.724463814594604, 0.689312832713156]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.02364210575544493, 1.046030951749793, 0.85]
          orientation: [0, 0, 0.724463814594604, 0.689312832713156]
      id: shelf_middle
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.02364210575544493, 1.046030951749793, 0.6]
          orientation: [0, 0, 0.724463814594604, 0.689312832713156]
    - primitive_poses:
        - orientation: [0, 0, 0.724463814594604, 0.689312832713156]
          position: [-0.02364210575544493, 1.046030951749793, 1.1]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.02364210575544493, 1.046030951749793, 1.35]
          orientation: [0, 0, 0.724463814594604, 0.689312832713156]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.02364210575544493, 1.046030951749793, 1.6]
          orientation: [0, 0, 0.724463814594604, 0.689312832713156]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.724463814594604, 0.689312832713156]
          position: [-0.02364210575544493, 1.046030951749793, 0.9]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85
name: ""