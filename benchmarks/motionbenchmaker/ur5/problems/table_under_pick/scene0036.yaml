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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.01237549518442011, 0.7519499633880885, 1.224888922141463]
          orientation: [0, 0, 0.6772309299196476, 0.7357705264280225]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - position: [-0.4707084880970671, 0.6481330521363703, 1.274888922141463]
          orientation: [0, 0, 0.6370973048536103, 0.7707833834147347]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitive_poses:
        - position: [0.07944523163537043, 1.22110136638865, 1.274888922141463]
          orientation: [0, 0, 0.7688178074796933, 0.6394678873110965]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [0, 0, 0.4036250596268844, 0.9149244839008268]
          position: [0.2906092438868494, 0.8858623723571105, 1.324888922141463]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - position: [-0.2739249243688889, 0.5134019575679861, 1.324888922141463]
          orientation: [0, 0, 0.06803283148180225, 0.9976830828677855]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - position: [0.2067115359068435, 0.5983375073201809, 1.324888922141463]
          orientation: [0, 0, 0.7817943574258212, 0.6235363523461542]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.9912911606047115, 0.1316884008064645]
          position: [-0.1096931472723455, 0.8887187846686007, 1.324888922141463]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.7762579985364753, 1.476743805703222, 0.7748889221414628]
          orientation: [0, 0, 0.6772309299196476, 0.7357705264280225]
    - primitive_poses:
        - position: [-0.8507028801447802, 0.5798280016266486, 0.7748889221414628]
          orientation: [0, 0, 0.6772309299196476, 0.7357705264280225]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.917916298052607, 1.336125695998646, 0.7748889221414628]
          orientation: [0, 0, 0.6772309299196476, 0.7357705264280225]
    - primitive_poses:
        - position: [0.843471416444302, 0.4392098919220723, 0.7748889221414628]
          orientation: [0, 0, 0.6772309299196476, 0.7357705264280225]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.03360670895391343, 0.957976848812647, 1.124888922141463]
          orientation: [0, 0, 0.6772309299196476, 0.7357705264280225]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85