robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.02330144205933649, 1.05966006121805, 1.38]
          orientation: [0, 0, 0.8390385723306412, 0.5440719383880775]
      id: Can1
    - id: Can2
      primitive_poses:
        - position: [-0.3316033487348968, 0.7028361039314016, 1.38]
          orientation: [0, 0, 0.8390385723306412, 0.5440719383880775]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.8390385723306412, 0.5440719383880775]
          position: [-0.1894554634645949, 0.5472955260479532, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.5181321699622676, 0.8385450714328666, 0.7799999999999999]
          orientation: [0, 0, 0.8390385723306412, 0.5440719383880775]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - position: [0.04034328114231259, 0.8690403645569985, 0.7799999999999999]
          orientation: [0, 0, 0.8390385723306412, 0.5440719383880775]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8390385723306412, 0.5440719383880775]
          position: [-0.1087819904364888, 0.5833444477471816, 0.7799999999999999]
      id: Can6
    - primitive_poses:
        - position: [-0.3856798294996453, 0.8977313673860993, 1.08]
          orientation: [0, 0, 0.8390385723306412, 0.5440719383880775]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.3147858526050619, 0.710350997965408, 1.08]
          orientation: [0, 0, 0.8390385723306412, 0.5440719383880775]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.2265616004529931, 0.7331926493499732, 1.08]
          orientation: [0, 0, 0.8390385723306412, 0.5440719383880775]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.2636882364770624, 1.061772943735029, 0.6999999999999998]
          orientation: [0, 0, 0.8390385723306409, 0.5440719383880775]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.8390385723306409, 0.5440719383880775]
          position: [-0.2636882364770624, 1.061772943735029, 1]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.2636882364770624, 1.061772943735029, 1.3]
          orientation: [0, 0, 0.8390385723306409, 0.5440719383880775]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.2636882364770624, 1.061772943735029, 1.6]
          orientation: [0, 0, 0.8390385723306409, 0.5440719383880775]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.8390385723306409, 0.5440719383880775]
          position: [0.1928091059532346, 1.265758669593669, 0.82]
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_right
      primitive_poses:
        - position: [-0.7201855789073595, 0.8577872178763897, 0.82]
          orientation: [0, 0, 0.8390385723306409, 0.5440719383880775]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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