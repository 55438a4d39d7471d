world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [-1.001997657875668, 0.03565736615699529, 0.4400000000000001]
          orientation: [0, 0, 0.9952060640968043, 0.09780025554643365]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
      primitive_poses:
        - position: [-0.7126374983051265, -0.04743624693173713, 1.44]
          orientation: [0, 0, 0.9952060640968043, 0.09780025554643365]
    - primitive_poses:
        - orientation: [0, 0, 0.9952060640968043, 0.09780025554643365]
          position: [-0.7526016444213135, -0.2488082492763568, 0.4400000000000001]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.9202857168449261, 0.447388849997236, 0.6900000000000001]
          orientation: [0, 0, 0.9952060640968043, 0.09780025554643365]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitive_poses:
        - position: [-0.6076585303324581, 0.4815335181989505, 0.6900000000000001]
          orientation: [0, 0, 0.9952060640968043, 0.09780025554643365]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9952060640968043, 0.09780025554643365]
          position: [-1.011133651673533, -0.01037723093249682, 0.9400000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.9952060640968043, 0.09780025554643365]
          position: [-0.7302038907256674, -0.1359500764381029, 0.9400000000000001]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9952060640968043, 0.09780025554643365]
          position: [-0.9604171453718259, 0.2451739422667657, 1.19]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.6071109954768397, 0.4842924459115261, 1.19]
          orientation: [0, 0, 0.9952060640968043, 0.09780025554643365]
    - primitive_poses:
        - position: [-1.056066278899878, -0.2367844983083061, 1.44]
          orientation: [0, 0, 0.9952060640968043, 0.09780025554643365]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9952060640968042, 0.09780025554643362]
          position: [-1.079246851043665, 0.6738304401491736, 0.82]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.9952060640968042, 0.09780025554643362]
          position: [-1.273909665823721, -0.3070397798809311, 0.82]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.9952060640968042, 0.09780025554643362]
          position: [-0.4907247190256021, 0.5570327512811403, 0.82]
    - primitive_poses:
        - orientation: [0, 0, 0.9952060640968042, 0.09780025554643362]
          position: [-0.6853875338056578, -0.4238374687489646, 0.82]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [-0.8823171924246614, 0.1249964857001045, 0.35]
          orientation: [0, 0, 0.9952060640968042, 0.09780025554643362]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.9952060640968042, 0.09780025554643362]
          position: [-0.8823171924246614, 0.1249964857001045, 0.85]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.8823171924246614, 0.1249964857001045, 0.6]
          orientation: [0, 0, 0.9952060640968042, 0.09780025554643362]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.8823171924246614, 0.1249964857001045, 1.1]
          orientation: [0, 0, 0.9952060640968042, 0.09780025554643362]
    - id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.9952060640968042, 0.09780025554643362]
          position: [-0.8823171924246614, 0.1249964857001045, 1.35]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top_top
      primitive_poses:
        - orientation: [0, 0, 0.9952060640968042, 0.09780025554643362]
          position: [-0.8823171924246614, 0.1249964857001045, 1.6]
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.9952060640968042, 0.09780025554643362]
          position: [-0.8823171924246614, 0.1249964857001045, 0.9]
      id: shelf_vert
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world