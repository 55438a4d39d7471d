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
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
          position: [0.6751624114810433, 0.8431763613000279, 0.4400000000000001]
    - primitive_poses:
        - position: [0.4557994846480802, 0.6327229849135457, 1.44]
          orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
          position: [0.2192590953054484, 0.8102752511468023, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9512861515862077, 0.6359119869040792, 0.6900000000000001]
          orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
    - primitive_poses:
        - position: [0.6610938513382331, 0.4786246503667178, 0.6900000000000001]
          orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
          position: [0.4326046859552962, 1.025245368538779, 0.9400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - id: Can6
      primitive_poses:
        - position: [0.4088695668225655, 0.6679495831584268, 0.9400000000000001]
          orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
          position: [0.9437355286637036, 0.6415796456708933, 1.19]
    - id: Can8
      primitive_poses:
        - position: [0.8692689094063636, 0.3223640073705802, 1.19]
          orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
          position: [0.493654799243268, 0.9794198501222384, 1.44]
    - primitive_poses:
        - orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
          position: [1.272790913065215, 0.6446582306956397, 0.82]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
          position: [0.4730295032882439, 1.24497621929131, 0.82]
    - id: leg_fl
      primitive_poses:
        - orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
          position: [0.9126001199078129, 0.1648013848294567, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
          position: [0.1128387101308415, 0.7651193734251271, 0.82]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
          position: [0.6928148115980283, 0.7048888020603833, 0.35]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6928148115980283, 0.7048888020603833, 0.85]
          orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
    - primitive_poses:
        - position: [0.6928148115980283, 0.7048888020603833, 0.6]
          orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6928148115980283, 0.7048888020603833, 1.1]
          orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6928148115980283, 0.7048888020603833, 1.35]
          orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6928148115980283, 0.7048888020603833, 1.6]
          orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6928148115980283, 0.7048888020603833, 0.9]
          orientation: [0, 0, 0.4470357991281737, 0.894516067098761]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""