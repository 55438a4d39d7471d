name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
    - id: Can1
      pose:
        position: [-0.0328009024873744, 0.07031133113027171, 0.1467498877144253]
        orientation: [0, 0, 0.3029044749533022, 0.953020922673403]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.85, 0, 0.8]
          orientation: [0, 0, 0, 1]
    - id: Cube
      pose:
        position: [-0.402188498960852, 1.243247859894833, 0.1467498877144253]
        orientation: [0, 0, -0.4575821719976889, 0.8891673385082683]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.75, 0.4, 0.85]
          orientation: [0, 0, 0, 1]
    - id: Object1
      pose:
        position: [0.4307808574697152, -0.3665752535144914, 0.1467498877144253]
        orientation: [0, 0, 0.5329647976338644, 0.8461374146573911]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.35, 0, 0.85]
          orientation: [0, 0, 0, 1]
    - id: Object2
      pose:
        position: [0.06521445134901746, 0.99977282685048, 0.1467498877144253]
        orientation: [0, 0, -0.1403609830607335, 0.990100396138808]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.05, -0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object3
      pose:
        position: [-0.205356975208524, 0.9931016318884955, 0.1467498877144253]
        orientation: [0, 0, -0.4449185560599939, 0.8955710348562476]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.65, 0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object4
      pose:
        position: [0.09573063960866499, 0.3276294674891786, 0.1467498877144253]
        orientation: [0, 0, 0.07096438298012167, 0.9974788500756547]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.65, -0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object5
      pose:
        position: [-0.3465568958169153, 1.029829920293258, 0.1467498877144253]
        orientation: [0, 0, -0.1731909036647299, 0.9848882733019996]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.05, 0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: table_leg_left_back
      pose:
        position: [0.001572536232969199, 0.04377848444012439, 0.1467498877144253]
        orientation: [0, 0, 0.3029044749533022, 0.953020922673403]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.5, 0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_left_front
      pose:
        position: [0.001572536232969199, 0.04377848444012439, 0.1467498877144253]
        orientation: [0, 0, 0.3029044749533022, 0.953020922673403]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6, 0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_right_back
      pose:
        position: [0.001572536232969199, 0.04377848444012439, 0.1467498877144253]
        orientation: [0, 0, 0.3029044749533022, 0.953020922673403]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.5, -0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_right_front
      pose:
        position: [0.001572536232969199, 0.04377848444012439, 0.1467498877144253]
        orientation: [0, 0, 0.3029044749533022, 0.953020922673403]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6, -0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_top
      pose:
        position: [0.001572536232969199, 0.04377848444012439, 0.1467498877144253]
        orientation: [0, 0, 0.3029044749533022, 0.953020922673403]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.05, 0, 0.7]
          orientation: [0, 0, 0, 1]