fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: ur5_robotiq85
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
    - primitive_poses:
        - position: [-0.2711640950741365, 0.8282976932106898, 1.319545272181456]
          orientation: [0, 0, 0.7920263442248699, 0.6104869122706794]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.5584952643037439, 0.8295077092771903]
          position: [-0.6158557544078054, 0.51835257941524, 1.369545272181456]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - position: [-0.3205981301395906, 1.29163868454268, 1.369545272181456]
          orientation: [0, 0, 0.990120669272325, 0.1402179028502546]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - position: [-0.1267748248632509, 1.06979211855486, 1.419545272181457]
          orientation: [0, 0, 0.9759444121554567, 0.2180195045919981]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - position: [-0.4645975565369861, 0.5532139356203438, 1.419545272181457]
          orientation: [0, 0, 0.6497825157241732, 0.760120176195294]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitive_poses:
        - position: [-0.01245163303058378, 0.7203243421102343, 1.419545272181457]
          orientation: [0, 0, 0.8533824775265364, 0.5212852837465022]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-0.5895027904876653, 0.8636055245541492, 1.419545272181457]
          orientation: [0, 0, 0.5890705711968669, 0.8080815937452092]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-1.274400884517452, 1.194123033353633, 0.8695452721814565]
          orientation: [0, 0, 0.7920263442248697, 0.6104869122706794]
    - primitive_poses:
        - orientation: [0, 0, 0.7920263442248697, 0.6104869122706794]
          position: [-1.045250570614271, 0.3237839421724578, 0.8695452721814565]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.3695729543803228, 1.626962515170753, 0.8695452721814565]
          orientation: [0, 0, 0.7920263442248697, 0.6104869122706794]
    - primitive_poses:
        - orientation: [0, 0, 0.7920263442248697, 0.6104869122706794]
          position: [0.5987232682835042, 0.7566234239895779, 0.8695452721814565]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-0.3378388081169739, 0.9753732286716053, 1.219545272181456]
          orientation: [0, 0, 0.7920263442248697, 0.6104869122706794]