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
        position: [0.1078747495455998, -0.03978480802546473, 0.1231643443415698]
        orientation: [0, 0, 0.9435352284794278, 0.3312722032079873]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.85, 0, 0.8]
          orientation: [0, 0, 0, 1]
    - id: Cube
      pose:
        position: [0.07432508140837935, -0.2384389098217468, 0.1231643443415698]
        orientation: [0, 0, 0.8959364938764388, 0.4441821686429951]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.75, 0.4, 0.85]
          orientation: [0, 0, 0, 1]
    - id: Object1
      pose:
        position: [0.285926316358912, 0.5556413254810559, 0.1231643443415698]
        orientation: [0, 0, 0.9973442943686514, 0.07283102697543815]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.35, 0, 0.85]
          orientation: [0, 0, 0, 1]
    - id: Object2
      pose:
        position: [0.28263451567029, 0.0839534511845446, 0.1231643443415698]
        orientation: [0, 0, 0.9759680201522647, 0.2179137986454018]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.05, -0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object3
      pose:
        position: [0.04872611884334652, 0.5098188401614026, 0.1231643443415698]
        orientation: [-0, -0, -0.9890019867451366, 0.1479022319445272]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.65, 0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object4
      pose:
        position: [0.1254892649887895, 0.09160777978831938, 0.1231643443415698]
        orientation: [0, 0, 0.9573580373624193, 0.2889041160966326]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.65, -0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: Object5
      pose:
        position: [-0.1459492481350048, 1.098709124513529, 0.1231643443415698]
        orientation: [-0, -0, -0.9690187715029466, 0.2469870856440076]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.05, 0.2, 0.9]
          orientation: [0, 0, 0, 1]
    - id: table_leg_left_back
      pose:
        position: [0.08451389670078197, -0.05942960309677678, 0.1231643443415698]
        orientation: [0, 0, 0.9435352284794277, 0.3312722032079874]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.5, 0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_left_front
      pose:
        position: [0.08451389670078197, -0.05942960309677678, 0.1231643443415698]
        orientation: [0, 0, 0.9435352284794277, 0.3312722032079874]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6, 0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_right_back
      pose:
        position: [0.08451389670078197, -0.05942960309677678, 0.1231643443415698]
        orientation: [0, 0, 0.9435352284794277, 0.3312722032079874]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.5, -0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_leg_right_front
      pose:
        position: [0.08451389670078197, -0.05942960309677678, 0.1231643443415698]
        orientation: [0, 0, 0.9435352284794277, 0.3312722032079874]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.6, -0.85, 0.35]
          orientation: [0, 0, 0, 1]
    - id: table_top
      pose:
        position: [0.08451389670078197, -0.05942960309677678, 0.1231643443415698]
        orientation: [0, 0, 0.9435352284794277, 0.3312722032079874]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.05, 0, 0.7]
          orientation: [0, 0, 0, 1]