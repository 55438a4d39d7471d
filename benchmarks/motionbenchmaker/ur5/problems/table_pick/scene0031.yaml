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
        position: [-0.01579322796605331, -0.02158449147523517, 0.0859298286407858]
        orientation: [0, 0, 0.4963950164548578, 0.8680967616796997]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.85, 0, 0.8]
          orientation: [0, 0, 0, 1]
    - id: Cube
      pose:
        position: [-0.7521678942639257, 0.4545003955251163, 0.0859298286407858]
        orientation: [0, 0, -0.08381735056490482, 0.9964811346655188]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.75, 0.4, 0.85]
          orientation: [0, 0, 0, 1]
    - id: Object1
      pose:
        position: [-0.3565397590883008, 0.3365957856796226, 0.0859298286407858]
        orientation: [0, 0, 0.281649853179361, 0.9595172537292096]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.35, 0, 0.85]
          orientation: [0, 0, 0, 1]
    - id: Object2
      pose:
        position: [0.6814184197821702, -0.3058297501011893, 0.0859298286407858]
        orientation: [0, 0, 0.7630167367027059, 0.6463787276137372]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.05, -0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object3
      pose:
        position: [0.5391859822931518, 0.1430490078267626, 0.0859298286407858]
        orientation: [0, 0, 0.8258894524145556, 0.5638320781849727]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.65, 0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object4
      pose:
        position: [0.04381155731515316, 0.9069813757527864, 0.0859298286407858]
        orientation: [0, 0, -0.2265518346978355, 0.9739991099559818]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.65, -0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object5
      pose:
        position: [-0.316266573783321, 0.1093134213645542, 0.0859298286407858]
        orientation: [0, 0, 0.3053318871791439, 0.952245996931267]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.05, 0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: table_leg_left_back
      pose:
        position: [0.02657861332404982, -0.03571734262887588, 0.0859298286407858]
        orientation: [0, 0, 0.4963950164548578, 0.8680967616796997]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.5, 0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_left_front
      pose:
        position: [0.02657861332404982, -0.03571734262887588, 0.0859298286407858]
        orientation: [0, 0, 0.4963950164548578, 0.8680967616796997]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6, 0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_right_back
      pose:
        position: [0.02657861332404982, -0.03571734262887588, 0.0859298286407858]
        orientation: [0, 0, 0.4963950164548578, 0.8680967616796997]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.5, -0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_right_front
      pose:
        position: [0.02657861332404982, -0.03571734262887588, 0.0859298286407858]
        orientation: [0, 0, 0.4963950164548578, 0.8680967616796997]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6, -0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_top
      pose:
        position: [0.02657861332404982, -0.03571734262887588, 0.0859298286407858]
        orientation: [0, 0, 0.4963950164548578, 0.8680967616796997]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.05, 0, 0.7]
          orientation: [0, 0, 0, 1]