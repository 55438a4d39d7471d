name: ""
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitive_poses:
        - position: [-0.0134785195814725, 0.8658947515168596, 1.307742708415915]
          orientation: [0, 0, 0.7670941189311536, 0.6415345763879278]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - id: Cube
      primitive_poses:
        - position: [-0.3928976793113833, 0.6653908978111247, 1.357742708415915]
          orientation: [0, 0, 0.8994057676487547, 0.4371147047631259]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - position: [-0.1252069889762624, 1.416970282198003, 1.357742708415915]
          orientation: [0, 0, 0.362030788946724, 0.93216613747476]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.5926927901349996, 0.8054286166520219]
          position: [0.1474515718112762, 1.1814926859093, 1.407742708415915]
    - primitive_poses:
        - position: [-0.2021345993470158, 0.5763901725789647, 1.407742708415915]
          orientation: [0, 0, 0.64019692379564, 0.7682108426484231]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.9982478720828893, 0.05917081951421263]
          position: [0.1907630317484376, 0.6992225217190222, 1.407742708415915]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.9823050189293601, 0.1872881464113249]
          position: [-0.3481837610485272, 0.9597908437169074, 1.407742708415915]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.7670941189311533, 0.6415345763879278]
          position: [-1.004189056075209, 1.363753992211042, 0.8577427084159146]
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.7670941189311533, 0.6415345763879278]
          position: [-0.8450089589374372, 0.4779426710623395, 0.8577427084159146]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.7670941189311533, 0.6415345763879278]
          position: [0.6690101060945624, 1.664427509026833, 0.8577427084159146]
    - primitive_poses:
        - position: [0.8281902032323341, 0.7786161878781305, 0.8577427084159146]
          orientation: [0, 0, 0.7670941189311533, 0.6415345763879278]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-0.08799942642143738, 1.071185090044586, 1.207742708415914]
          orientation: [0, 0, 0.7670941189311533, 0.6415345763879278]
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world