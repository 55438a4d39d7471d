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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.9988413164316493, 0.04812509313331345]
          position: [-0.8335277369520635, 0.1611991221174103, 1.223159088866431]
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, 0.788578209860726, 0.6149344736903711]
          position: [-0.892528471199214, -0.2543010868342815, 1.273159088866431]
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, 0.8192640358264572, 0.5734164626180052]
          position: [-1.305528092099864, 0.2224818748460409, 1.273159088866431]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [-1.081284776706726, 0.2978368273881387, 1.323159088866431]
          orientation: [0, 0, 0.820912176485021, 0.5710544619374116]
      id: Object2
    - id: Object3
      primitive_poses:
        - position: [-0.7693697480237165, -0.02140230040349911, 1.323159088866431]
          orientation: [-0, -0, -0.9850912377201722, 0.1720327101656536]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - orientation: [0, 0, 0.9998087842726414, 0.0195549198736012]
          position: [-0.6704642012797458, 0.3993663790236135, 1.323159088866431]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [-1.004827158525568, -0.1100020249639069, 1.323159088866431]
          orientation: [-0, -0, -0.9086403952570604, 0.4175794919618221]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.9988413164316492, 0.04812509313331344]
          position: [-1.590196427075225, -0.658961156587087, 0.7731590888664309]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-0.6943652713355871, -0.745485953068701, 0.7731590888664309]
          orientation: [0, 0, 0.9988413164316492, 0.04812509313331344]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-1.426760700387732, 1.033164359810007, 0.7731590888664309]
          orientation: [0, 0, 0.9988413164316492, 0.04812509313331344]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.5309295446480938, 0.9466395633283928, 0.7731590888664309]
          orientation: [0, 0, 0.9988413164316492, 0.04812509313331344]
    - primitive_poses:
        - orientation: [0, 0, 0.9988413164316492, 0.04812509313331344]
          position: [-1.06056298586166, 0.1438392033706529, 1.123159088866431]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""