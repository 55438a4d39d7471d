name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.8458837705309324, 0.5333672719171783]
          position: [-0.3398119698026098, 0.8121739028367523, 1.177093380785579]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - id: Cube
      primitive_poses:
        - orientation: [-0, -0, -0.9979589164007578, 0.06385922937387618]
          position: [-0.6435223825557485, 0.6396160070764716, 1.227093380785579]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [-0.5540533113624423, 1.160167725397514, 1.227093380785579]
          orientation: [0, 0, 0.9970673114266, 0.07652957914774847]
      id: Object1
    - id: Object2
      primitive_poses:
        - position: [-0.2937972535229105, 1.140037972783325, 1.277093380785579]
          orientation: [0, 0, 0.249521187704936, 0.9683693390883038]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.7832384848710123, 0.621721381180478]
          position: [-0.39796698480474, 0.5143820651418404, 1.277093380785579]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - position: [-0.1174222500724871, 0.7377063857891085, 1.277093380785579]
          orientation: [-0, -0, -0.9763362948864962, 0.216257807459774]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.9059940042778065, 0.4232905198710055]
          position: [-0.6899372349894084, 0.8800231163227984, 1.277093380785579]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.8458837705309324, 0.5333672719171783]
          position: [-1.408875737230054, 1.015596806899348, 0.7270933807855788]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-1.020940901384326, 0.2034967126145688, 0.7270933807855788]
          orientation: [0, 0, 0.8458837705309324, 0.5333672719171783]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.1250911075300852, 1.74836260794128, 0.7270933807855788]
          orientation: [0, 0, 0.8458837705309324, 0.5333672719171783]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.8458837705309324, 0.5333672719171783]
          position: [0.5130259433758133, 0.9362625136564997, 0.7270933807855788]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-0.4479248969271203, 0.9759296602779239, 1.077093380785579]
          orientation: [0, 0, 0.8458837705309324, 0.5333672719171783]