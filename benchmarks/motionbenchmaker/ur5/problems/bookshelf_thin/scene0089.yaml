robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.6818333738754544, 0.9641615081712417, 0.4400000000000001]
          orientation: [0, 0, 0.2872122135724917, 0.9578669763462929]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.2872122135724917, 0.9578669763462929]
          position: [0.3756950155704589, 0.8835234081437195, 1.44]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.2872122135724917, 0.9578669763462929]
          position: [0.5593551144832373, 0.6048004767086996, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.2872122135724917, 0.9578669763462929]
          position: [1.045073574419934, 0.4129074572906347, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8402140940037592, 0.1785683307215369, 0.6900000000000001]
          orientation: [0, 0, 0.2872122135724917, 0.9578669763462929]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8292042599496018, 0.740511158324322, 0.9400000000000001]
          orientation: [0, 0, 0.2872122135724917, 0.9578669763462929]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4601928896515329, 0.7552892663604849, 0.9400000000000001]
          orientation: [0, 0, 0.2872122135724917, 0.9578669763462929]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8970937846144383, 0.6374818806514414, 1.19]
          orientation: [0, 0, 0.2872122135724917, 0.9578669763462929]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7733515050840227, 0.2800391286649382, 1.19]
          orientation: [0, 0, 0.2872122135724917, 0.9578669763462929]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6597446067237994, 0.9976834651381639, 1.44]
          orientation: [0, 0, 0.2872122135724917, 0.9578669763462929]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.307202214794371, 0.3785900322768603, 0.82]
          orientation: [0, 0, 0.2872122135724916, 0.9578669763462929]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7569800256255548, 1.213608321026439, 0.82]
          orientation: [0, 0, 0.2872122135724916, 0.9578669763462929]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8061912415446237, 0.04845671877557026, 0.82]
          orientation: [0, 0, 0.2872122135724916, 0.9578669763462929]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2559690523758071, 0.8834750075251493, 0.82]
          orientation: [0, 0, 0.2872122135724916, 0.9578669763462929]
    - primitive_poses:
        - position: [0.7815856335850891, 0.6310325199010047, 0.35]
          orientation: [0, 0, 0.2872122135724916, 0.9578669763462929]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7815856335850891, 0.6310325199010047, 0.85]
          orientation: [0, 0, 0.2872122135724916, 0.9578669763462929]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7815856335850891, 0.6310325199010047, 0.6]
          orientation: [0, 0, 0.2872122135724916, 0.9578669763462929]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7815856335850891, 0.6310325199010047, 1.1]
          orientation: [0, 0, 0.2872122135724916, 0.9578669763462929]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7815856335850891, 0.6310325199010047, 1.35]
          orientation: [0, 0, 0.2872122135724916, 0.9578669763462929]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7815856335850891, 0.6310325199010047, 1.6]
          orientation: [0, 0, 0.2872122135724916, 0.9578669763462929]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.7815856335850891, 0.6310325199010047, 0.9]
          orientation: [0, 0, 0.2872122135724916, 0.9578669763462929]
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
robot_model_name: ur5_robotiq85
name: ""